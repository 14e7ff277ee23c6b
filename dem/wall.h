#pragma once
// A wall: a rigid surface the particles contact (plane, plate, box, cylinder, cone/frustum, mesh), with a
// material and a motion. The shape lives in its own local frame (dem/geometry/); the wall's pose maps
// it to the world: x_world = orientation * x_local + position.
//
// Motion: kinematic (translation velocity plus rotation at angular velocity about an axis through a
// centre point, both constant within [start, stop) ) or driven from outside (the co-simulation sets
// pose and twist every coupling step and reads the wrench back).
#include <limits>
#include <string>

#include "dem/geometry/shape.h"
#include "dem/types.h"

namespace rollsim::dem {

struct WallMotion {
  enum class Kind { Fixed, Kinematic, External } kind = Kind::Fixed;
  Vec3 velocity = Vec3::Zero();          // m/s, of the rotation centre
  Vec3 angular_velocity = Vec3::Zero();  // rad/s, world frame
  Vec3 rotation_centre = Vec3::Zero();   // m, world frame at t = start
  double start_time_s = 0.0;
  double stop_time_s = std::numeric_limits<double>::infinity();
};

struct Wall {
  std::string name;
  geometry::Shape shape;
  std::int32_t material = 0;
  Vec3 position = Vec3::Zero();            // m, initial pose of the local frame
  Quat orientation = Quat::Identity();
  WallMotion motion;
  Vec3 torque_reference = Vec3::Zero();    // m, world frame at t = 0; moves with the wall
};

// The part of a wall that changes during a run.
struct WallState {
  Vec3 position = Vec3::Zero();          // m, origin of the local frame
  Quat orientation = Quat::Identity();
  Vec3 velocity = Vec3::Zero();          // m/s, of the local origin
  Vec3 angular_velocity = Vec3::Zero();  // rad/s
  Vec3 torque_reference = Vec3::Zero();  // m, current torque reference point
  Vec3 force = Vec3::Zero();             // N, from all particles on the wall, this step
  Vec3 torque = Vec3::Zero();            // N m, about torque_reference
  // pose when the neighbour list was last built, to bound how far the surface has moved since
  Vec3 position_at_build = Vec3::Zero();
  Quat orientation_at_build = Quat::Identity();

  // Exactly the identity (a fixed box wall, a floor): the transforms below skip the rotation, which the force
  // loop would otherwise do three times per wall contact (rotating by the identity gives the same values).
  bool unrotated() const {
    return orientation.w() == 1.0 && orientation.x() == 0.0 && orientation.y() == 0.0 && orientation.z() == 0.0;
  }
  Vec3 to_local(const Vec3& x) const { return unrotated() ? Vec3(x - position) : orientation.conjugate() * (x - position); }
  Vec3 to_world_direction(const Vec3& d) const { return unrotated() ? d : orientation * d; }
  Vec3 to_world_point(const Vec3& p) const { return unrotated() ? Vec3(p + position) : orientation * p + position; }
  // Velocity of the wall's material point at world position x.
  Vec3 point_velocity(const Vec3& x) const { return velocity + angular_velocity.cross(x - position); }
};

// Pose and twist of a kinematic wall at time t (closed form, so there is no drift over long runs).
void kinematic_pose(const Wall& wall, double t, WallState& state);

}  // namespace rollsim::dem
