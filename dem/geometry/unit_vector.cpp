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

}  // namespace rollsim::dem::geometry
