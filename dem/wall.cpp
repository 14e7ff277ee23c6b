#include "dem/wall.h"

#include <algorithm>

namespace rollsim::dem {

void kinematic_pose(const Wall& wall, double t, WallState& s) {
  const WallMotion& m = wall.motion;
  if (m.kind != WallMotion::Kind::Kinematic) return;
  const double active = std::clamp(t, m.start_time_s, m.stop_time_s) - m.start_time_s;  // s of motion so far
  const double w = m.angular_velocity.norm();
  const Quat spin = w > 0 ? Quat(Eigen::AngleAxisd(w * active, m.angular_velocity / w)) : Quat::Identity();
  const Vec3 centre = m.rotation_centre + m.velocity * active;
  s.position = centre + spin * (wall.position - m.rotation_centre);
  s.orientation = (spin * wall.orientation).normalized();
  s.torque_reference = centre + spin * (wall.torque_reference - m.rotation_centre);
  const bool moving = t >= m.start_time_s && t < m.stop_time_s;
  s.angular_velocity = moving ? m.angular_velocity : Vec3::Zero();
  // velocity of the local origin: v_c + w x (origin - centre)
  s.velocity = moving ? Vec3(m.velocity + m.angular_velocity.cross(s.position - centre)) : Vec3::Zero();
}

}  // namespace rollsim::dem
