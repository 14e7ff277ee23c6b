#pragma once
// The device as Bullet integrates it: a tractor frame on a prescribed forward motion, an implement frame
// on a hitch that leaves vertical travel and pitch free, and rollers on revolute joints, each driven by a
// motor at a set speed with a torque limit or free-rolling. World frame: x forward (the direction of
// travel), y to the left, z up. Every pose is the one at t = 0; the machine file (machines/*.yaml, read
// by coupling/machine_file.h) is where the numbers come from.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "mbd/rigid_body.h"
#include "mbd/types.h"

namespace rollsim::mbd {

// Forward motion of the tractor frame along world +x: at rest until start_s, then constant acceleration
// up to speed_m_s over ramp_s (0: it starts at full speed), then constant speed. Closed form in time.
struct TractorMotion {
  double speed_m_s = 0.0;
  double start_s = 0.0;
  double ramp_s = 0.0;

  double distance_m(double t) const;
  double speed_at(double t) const;
  double acceleration_at(double t) const;
};

// Pushes the implement down with preload_N + stiffness_N_per_m * travel, travel being the hitch's upward
// travel from its start position (a spring compressed further as the implement rises).
struct DownForceSpring {
  double preload_N = 0.0;
  double stiffness_N_per_m = 0.0;
};

// The hitch held by the tractor's linkage instead of floating (a kinematic depth, as a DEM code moves a geometry
// on a prescribed path): the slider lowered from its start position at a steady speed to target_travel_m (upward
// travel, negative: down) over lowering_s, then held there, and the frame held level (pitch 0). The soil's force
// then no longer moves the machine: what holding it takes is the soil's vertical force less the machine's weight.
struct HitchHold {
  double target_travel_m = 0.0;
  double lowering_s = 0.0;  // 0: at the target from the start
  double travel_at(double t) const { return lowering_s > 0.0 && t < lowering_s ? target_travel_m * t / lowering_s : target_travel_m; }
  double speed_at(double t) const { return lowering_s > 0.0 && t < lowering_s ? target_travel_m / lowering_s : 0.0; }
};

// The hitch: a slider that moves vertically on the tractor frame (the linkage) and carries the pitch
// axis, which runs along world y through pivot_m.
struct HitchSpec {
  Vec3 pivot_m = Vec3::Zero();  // world, t = 0
  double slider_mass_kg = 1.0;  // moves vertically with the implement but does not pitch
  double travel_min_m = -std::numeric_limits<double>::infinity();  // vertical travel from the start position
  double travel_max_m = std::numeric_limits<double>::infinity();
  double pitch_min_rad = -std::numeric_limits<double>::infinity();  // about +y (nose down is positive)
  double pitch_max_rad = std::numeric_limits<double>::infinity();
  DownForceSpring down_force;
  std::optional<HitchHold> hold;  // none: the implement floats on the soil under its weight and the down force
};

struct RollerDrive {
  enum class Kind { free, motor } kind = Kind::free;
  double speed_rad_s = 0.0;       // motor: target joint speed (positive: rolling forward, see RollerMount)
  double torque_limit_N_m = 0.0;  // motor: the most it can apply, either way
};

struct RollerMount {
  RigidBodySpec body;
  Pose shape_pose;                        // the shape frame in the world at t = 0
  // The joint axis, world frame at t = 0, through the centre of mass. Positive rotation about it is the
  // positive joint speed; +y is rolling forward when the machine travels in +x.
  Vec3 axis = Vec3::UnitY();
  RollerDrive drive;
};

struct FramePart {
  RigidBodySpec body;                     // its collision shape is ignored: the frame touches nothing
  Pose shape_pose;                        // the body's shape frame in the world at t = 0
};

struct MachineSpec {
  std::string name;
  TractorMotion tractor;
  HitchSpec hitch;
  FramePart frame;
  std::vector<RollerMount> rollers;
};

// A rigid floor Bullet collides the rollers with (tests, runs on hard ground); a machine on soil has none.
struct RigidGround {
  double height_m = 0.0;  // the plane z = height_m
  double friction = 0.8;
};

struct WorldSettings {
  Vec3 gravity_m_s2 = Vec3(0, 0, -9.81);
  double time_step_s = 1e-3;
  std::optional<RigidGround> ground;
  int solver_iterations = 50;
};

// Throws std::invalid_argument for the first problem found, naming the part.
void validate(const MachineSpec& machine);
void validate(const WorldSettings& world);

// What the soil carries of the machine, kg: the hitch slider, the frame (its ballast included) and the rollers; the
// tractor's prescribed motion carries the rest.
double carried_mass_kg(const MachineSpec& machine);

}  // namespace rollsim::mbd
