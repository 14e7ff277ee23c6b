#include "dem/geometry/shape_tessellation.h"

#include <cmath>
#include <numbers>

#include "dem/geometry/mesh_cleanup.h"
#include "dem/geometry/ring_stack_mesh.h"

namespace rollsim::dem::geometry {

TriangleMesh tessellate(const Box& box) {
  std::vector<Vec3> corners;  // bit 0: +x, bit 1: +y, bit 2: +z
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(((i & 1) ? 1 : -1) * box.half_extents.x(), ((i & 2) ? 1 : -1) * box.half_extents.y(),
                         ((i & 4) ? 1 : -1) * box.half_extents.z());
  std::vector<Triangle> triangles;
  for (int f = 0; f < 6; ++f) {
    if (!box.face_enabled[static_cast<std::size_t>(f)]) continue;
    const int a = f / 2, bit = 1 << a, b = 1 << ((a + 1) % 3), c = 1 << ((a + 2) % 3);
    const int base = (f % 2) ? bit : 0;
    // Corners of the face in the order b, then c: counter-clockwise seen from +axis a.
    std::array<std::int32_t, 4> q{base, base | b, base | b | c, base | c};
    if (!(f % 2)) std::swap(q[1], q[3]);  // the -side faces the other way
    triangles.push_back({q[0], q[1], q[2]});
    triangles.push_back({q[0], q[2], q[3]});
  }
  clean_triangle_soup(corners, triangles);
  return TriangleMesh(std::move(corners), std::move(triangles));
}

TriangleMesh tessellate(const RectanglePlate& p) {
  const Vec3 u = p.half_extent_u * p.axis_u, v = p.half_extent_v * p.axis_v;
  return TriangleMesh({p.centre - u - v, p.centre + u - v, p.centre + u + v, p.centre - u + v}, {{0, 1, 2}, {0, 2, 3}});
}

namespace {
TriangleMesh revolve(const detail::AxisymmetricProfile& s, double tol) {
  const std::int32_t n = circle_segments(std::max(s.r0, s.r1), tol);
  const double spacing = 2.0 * (2.0 * std::numbers::pi * std::max(s.r0, s.r1) / n);
  RingStack stack;
  stack.columns = n;
  for (double z : axial_levels(s.z0, s.z1, spacing)) {
    const double r = s.r0 + (s.r1 - s.r0) * (z - s.z0) / (s.z1 - s.z0);
    for (std::int32_t j = 0; j < n; ++j) {
      const double a = 2.0 * std::numbers::pi * j / n;
      stack.points.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
  }
  stack.cap_first = s.disc_z0;
  stack.cap_last = s.disc_z1;
  return ring_stack_mesh(stack);
}
}  // namespace

TriangleMesh tessellate(const Cylinder& cylinder, double tol) { return revolve(cylinder.profile(), tol); }
TriangleMesh tessellate(const Frustum& frustum, double tol) { return revolve(frustum.profile(), tol); }

}  // namespace rollsim::dem::geometry
