#pragma once
// Value types of the rigid-body side. SI throughout: m, s, kg, N, rad. Eigen in the interface; Bullet
// (double precision) stays inside the .cpp files.
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rollsim::mbd {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

// A rigid transform: x_parent = orientation * x_local + position.
struct Pose {
  Vec3 position = Vec3::Zero();
  Quat orientation = Quat::Identity();

  Vec3 apply(const Vec3& x) const { return orientation * x + position; }
  Pose inverse() const {
    const Quat inv = orientation.conjugate();
    return {inv * -position, inv};
  }
  // (this * other): other's frame expressed in this pose's parent frame.
  Pose operator*(const Pose& other) const {
    return {orientation * other.position + position, (orientation * other.orientation).normalized()};
  }
};

// Pose and twist of a body's centre-of-mass frame, world frame.
struct BodyState {
  Pose pose;                             // of the body frame (origin at the centre of mass, principal axes)
  Vec3 velocity = Vec3::Zero();          // m/s, of the centre of mass
  Vec3 angular_velocity = Vec3::Zero();  // rad/s
};

}  // namespace rollsim::mbd
