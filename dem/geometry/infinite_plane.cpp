#include "dem/geometry/infinite_plane.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "dem/geometry/unit_vector.h"

namespace rollsim::dem::geometry {

InfinitePlane::InfinitePlane(const Vec3& point_m, const Vec3& outward_normal)
    : point(point_m), normal(unit_vector(outward_normal, "InfinitePlane normal")) {
  if (!point.allFinite()) throw std::invalid_argument("InfinitePlane point must be finite");
}

Aabb bounding_box(const InfinitePlane& plane) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  Aabb box{Vec3::Constant(-inf), Vec3::Constant(inf)};
  for (int a = 0; a < 3; ++a)
    if (std::abs(plane.normal[a]) == 1.0) box.lower[a] = box.upper[a] = plane.point[a];
  return box;
}

double bounding_radius(const InfinitePlane&) { return std::numeric_limits<double>::infinity(); }

}  // namespace rollsim::dem::geometry
