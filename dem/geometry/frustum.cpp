#include "dem/geometry/frustum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace rollsim::dem::geometry {

namespace {
void check_dimensions(double r0, double z0, double r1, double z1) {
  if (!std::isfinite(r0) || !std::isfinite(r1) || !std::isfinite(z0) || !std::isfinite(z1))
    throw std::invalid_argument("Frustum dimensions must be finite");
  if (r0 < 0.0 || r1 < 0.0 || !(r0 + r1 > 0.0))
    throw std::invalid_argument("Frustum radii must be >= 0 and not both zero");
  if (!(z1 > z0)) throw std::invalid_argument("Frustum needs z1 > z0");
}
}  // namespace

Frustum Frustum::solid(double r0, double z0, double r1, double z1) {
  check_dimensions(r0, z0, r1, z1);
  return {r0, z0, r1, z1, BodyModel::solid, r0 > 0.0, r1 > 0.0};
}

Frustum Frustum::shell(double r0, double z0, double r1, double z1, bool disc_at_z0, bool disc_at_z1) {
  check_dimensions(r0, z0, r1, z1);
  if ((disc_at_z0 && r0 == 0.0) || (disc_at_z1 && r1 == 0.0))
    throw std::invalid_argument("Frustum cannot have an end disc at a zero-radius (apex) end");
  return {r0, z0, r1, z1, BodyModel::thin_shell, disc_at_z0, disc_at_z1};
}

double Frustum::half_angle_rad() const { return std::atan2(r0_m - r1_m, z1_m - z0_m); }

Aabb bounding_box(const Frustum& f) {
  const double r = std::max(f.r0_m, f.r1_m);
  return {Vec3(-r, -r, f.z0_m), Vec3(r, r, f.z1_m)};
}

double bounding_radius(const Frustum& f) { return std::max(std::hypot(f.r0_m, f.z0_m), std::hypot(f.r1_m, f.z1_m)); }

}  // namespace rollsim::dem::geometry
