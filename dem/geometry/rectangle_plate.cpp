#include "dem/geometry/rectangle_plate.h"

#include <stdexcept>

#include "dem/geometry/unit_vector.h"

namespace rollsim::dem::geometry {

RectanglePlate::RectanglePlate(const Vec3& centre_m, const Vec3& normal_dir, const Vec3& in_plane_axis_u,
                               double half_extent_u_m, double half_extent_v_m)
    : centre(centre_m), normal(unit_vector(normal_dir, "RectanglePlate normal")) {
  const Vec3 u = in_plane_axis_u - in_plane_axis_u.dot(normal) * normal;
  if (!(u.norm() > 1e-9 * in_plane_axis_u.norm()))
    throw std::invalid_argument("RectanglePlate in-plane axis must not be parallel to the normal");
  axis_u = unit_vector(u, "RectanglePlate in-plane axis");
  axis_v = normal.cross(axis_u);
  if (!(half_extent_u_m > 0.0) || !(half_extent_v_m > 0.0) || !std::isfinite(half_extent_u_m) ||
      !std::isfinite(half_extent_v_m))
    throw std::invalid_argument("RectanglePlate half extents must be positive and finite");
  if (!centre.allFinite()) throw std::invalid_argument("RectanglePlate centre must be finite");
  half_extent_u = half_extent_u_m;
  half_extent_v = half_extent_v_m;
}

namespace {
template <class F>
void for_each_corner(const RectanglePlate& p, F&& f) {
  for (double su : {-1.0, 1.0})
    for (double sv : {-1.0, 1.0}) f(Vec3(p.centre + su * p.half_extent_u * p.axis_u + sv * p.half_extent_v * p.axis_v));
}
}  // namespace

Aabb bounding_box(const RectanglePlate& plate) {
  Aabb box;
  for_each_corner(plate, [&](const Vec3& c) { box.extend(c); });
  return box;
}

double bounding_radius(const RectanglePlate& plate) {
  double r = 0.0;
  for_each_corner(plate, [&](const Vec3& c) { r = std::max(r, c.norm()); });
  return r;
}

}  // namespace rollsim::dem::geometry
