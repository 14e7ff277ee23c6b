#pragma once
// A thin rectangular plate, contact from both sides (the stacking test's 440 x 400 mm baffle plate).
// Zero thickness: distances are unsigned and the normal points to the side the centre is on.
#include <algorithm>
#include <cmath>
#include <vector>

#include "dem/geometry/aabb.h"
#include "dem/geometry/surface_point.h"

namespace rollsim::dem::geometry {

struct RectanglePlate {
  Vec3 centre = Vec3::Zero();     // m, local frame
  Vec3 normal = Vec3::UnitZ();    // unit; the side reported when a centre lies exactly in the plate
  Vec3 axis_u = Vec3::UnitX();    // unit, in the plane: the direction of half_extent_u
  Vec3 axis_v = Vec3::UnitY();    // unit, normal x axis_u
  double half_extent_u = 0.5;     // m
  double half_extent_v = 0.5;     // m

  RectanglePlate() = default;
  // axis_u is made orthogonal to normal (Gram-Schmidt) then normalised. Throws std::invalid_argument for
  // zero or parallel directions or non-positive half extents.
  RectanglePlate(const Vec3& centre_m, const Vec3& normal, const Vec3& in_plane_axis_u, double half_extent_u_m,
                 double half_extent_v_m);
};

// Feature 0. Region: face inside the rectangle, edge when one in-plane coordinate is clamped, vertex at
// a corner. A plate is convex, so it never has more than one contact.
inline void collect_surface_points(const RectanglePlate& plate, const Vec3& centre, double range_m,
                                   std::vector<SurfacePoint>& out, bool /*deduplicate*/ = true) {
  const Vec3 rel = centre - plate.centre;
  const double du = rel.dot(plate.axis_u), dv = rel.dot(plate.axis_v), dn = rel.dot(plate.normal);
  const double cu = std::clamp(du, -plate.half_extent_u, plate.half_extent_u);
  const double cv = std::clamp(dv, -plate.half_extent_v, plate.half_extent_v);
  const int clamped = (cu != du) + (cv != dv);
  if (clamped == 0) {
    const double d = std::abs(dn);
    if (d < range_m)
      out.push_back({centre - dn * plate.normal, dn < 0.0 ? Vec3(-plate.normal) : plate.normal, d, 0,
                     SurfaceRegion::face});
    return;
  }
  const Vec3 q = plate.centre + cu * plate.axis_u + cv * plate.axis_v;
  const Vec3 w = centre - q;
  const double d = w.norm();
  if (!(d < range_m)) return;
  const Vec3 n = d > 0.0 ? Vec3(w / d) : plate.normal;
  out.push_back({q, n, d, 0, clamped == 1 ? SurfaceRegion::edge : SurfaceRegion::vertex});
}

Aabb bounding_box(const RectanglePlate& plate);
double bounding_radius(const RectanglePlate& plate);  // m, farthest corner from the local origin

}  // namespace rollsim::dem::geometry
