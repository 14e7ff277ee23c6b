#pragma once
// A one-sided infinite plane: the solid half-space lies behind it (a floor, a base plate far larger than
// the bed). Distances are signed, so a particle pushed through the plane is pushed back out.
#include <vector>

#include "dem/geometry/aabb.h"
#include "dem/geometry/surface_point.h"

namespace rollsim::dem::geometry {

struct InfinitePlane {
  Vec3 point = Vec3::Zero();      // m, any point of the plane, local frame
  Vec3 normal = Vec3::UnitZ();    // unit, outward (towards the free side)

  InfinitePlane() = default;
  // Normalises outward_normal; throws std::invalid_argument for a zero or non-finite one.
  InfinitePlane(const Vec3& point_m, const Vec3& outward_normal);
};

// Feature 0. Signed distance: negative behind the plane (inside the half-space). Reported while < range_m,
// however far behind the plane the centre is.
inline void collect_surface_points(const InfinitePlane& plane, const Vec3& centre, double range_m,
                                   std::vector<SurfacePoint>& out, bool /*deduplicate*/ = true) {
  const double d = (centre - plane.point).dot(plane.normal);
  if (d < range_m) out.push_back({centre - d * plane.normal, plane.normal, d, 0, SurfaceRegion::face});
}

// Infinite in every direction but one along an axis-aligned normal (there the box is flat).
Aabb bounding_box(const InfinitePlane& plane);
double bounding_radius(const InfinitePlane& plane);  // +infinity

}  // namespace rollsim::dem::geometry
