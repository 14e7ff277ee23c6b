#include "dem/geometry/display_mesh.h"

#include "dem/geometry/shape_tessellation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rollsim::dem::geometry {

namespace {

TriangleMesh plane_patch(const InfinitePlane& plane, const Aabb& region) {
  const Vec3 n = plane.normal;
  // two in-plane axes, u x v = n, so the triangles face the free side as the plane does
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 u = n.cross(helper).normalized(), v = n.cross(u);
  // the rectangle of the plane, along u and v, onto which the region's eight corners project
  double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo;
  for (int corner = 0; corner < 8; ++corner) {
    const Vec3 p((corner & 1) ? region.upper.x() : region.lower.x(), (corner & 2) ? region.upper.y() : region.lower.y(),
                 (corner & 4) ? region.upper.z() : region.lower.z());
    const Vec3 d = p - plane.point;
    u_lo = std::min(u_lo, d.dot(u));
    u_hi = std::max(u_hi, d.dot(u));
    v_lo = std::min(v_lo, d.dot(v));
    v_hi = std::max(v_hi, d.dot(v));
  }
  const Vec3& o = plane.point;
  std::vector<Vec3> corners{o + u_lo * u + v_lo * v, o + u_hi * u + v_lo * v, o + u_hi * u + v_hi * v,
                            o + u_lo * u + v_hi * v};
  return TriangleMesh(std::move(corners), {Triangle{0, 1, 2}, Triangle{0, 2, 3}});
}

// The output mesh of each shape, in its local frame.
struct DisplayMeshOf {
  const Aabb& region;
  double tolerance;
  TriangleMesh operator()(const InfinitePlane& s) const { return plane_patch(s, region); }
  TriangleMesh operator()(const TriangleMesh& s) const { return s; }
  // every other shape by its own tessellate(): with the chord tolerance where it is curved (cylinder, frustum),
  // without where it is flat (plate, box); a new shape declares its own beside its geometry
  template <class AnalyticShape>
  TriangleMesh operator()(const AnalyticShape& s) const {
    if constexpr (requires { tessellate(s, tolerance); }) {
      return tessellate(s, tolerance);
    } else {
      return tessellate(s);
    }
  }
};

}  // namespace

TriangleMesh display_mesh(const Shape& shape, const Aabb& region_local, double chord_tolerance_m) {
  return std::visit(DisplayMeshOf{region_local, chord_tolerance_m}, shape);
}

}  // namespace rollsim::dem::geometry
