#include "dem/geometry/unit_vector.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace rollsim::dem::geometry {

Vec3 unit_vector(const Vec3& v, std::string_view what) {
  const double n = v.norm();
  if (!std::isfinite(n) || n == 0.0)
    throw std::invalid_argument(std::string(what) + " must be a finite, non-zero vector");
  return v / n;
}

Vec3 any_perpendicular(const Vec3& n) {
  int least = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(n[a]) < std::abs(n[least])) least = a;
  return n.cross(Vec3::Unit(least)).normalized();
}

}  // namespace rollsim::dem::geometry
