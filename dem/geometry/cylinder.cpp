#include "dem/geometry/cylinder.h"

#include <cmath>
#include <stdexcept>

namespace rollsim::dem::geometry {

namespace {
void check_dimensions(double radius_m, double length_m) {
  if (!(radius_m > 0.0) || !(length_m > 0.0) || !std::isfinite(radius_m) || !std::isfinite(length_m))
    throw std::invalid_argument("Cylinder radius and length must be positive and finite");
}
}  // namespace

Cylinder Cylinder::solid(double radius_m, double length_m) {
  check_dimensions(radius_m, length_m);
  return {radius_m, length_m, BodyModel::solid, true, true};
}

Cylinder Cylinder::shell(double radius_m, double length_m, bool disc_at_minus_z, bool disc_at_plus_z) {
  check_dimensions(radius_m, length_m);
  return {radius_m, length_m, BodyModel::thin_shell, disc_at_minus_z, disc_at_plus_z};
}

Aabb bounding_box(const Cylinder& c) {
  const Vec3 h(c.radius_m, c.radius_m, 0.5 * c.length_m);
  return {-h, h};
}

double bounding_radius(const Cylinder& c) { return std::hypot(c.radius_m, 0.5 * c.length_m); }

}  // namespace rollsim::dem::geometry
