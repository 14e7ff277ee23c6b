#include "dem/geometry/shape.h"

#include <cmath>

namespace rollsim::dem::geometry {

Aabb bounding_box(const Shape& shape) {
  return std::visit([](const auto& s) { return bounding_box(s); }, shape);
}

double bounding_radius(const Shape& shape) {
  return std::visit([](const auto& s) { return bounding_radius(s); }, shape);
}

namespace {
bool parallel(const Vec3& axis, const Vec3& direction) {
  const double n = axis.norm();
  return n > 0.0 && axis.cross(direction).norm() <= 1e-12 * n;
}
// Any line along a plane's normal maps the plane onto itself; cylinders and frustums turn about local z
// through the origin, which is the axis the caller's rotation passes through.
struct Symmetry {
  const Vec3& axis;
  bool operator()(const InfinitePlane& p) const { return parallel(axis, p.normal); }
  bool operator()(const RectanglePlate&) const { return false; }
  bool operator()(const Box&) const { return false; }
  bool operator()(const Cylinder&) const { return parallel(axis, Vec3::UnitZ()); }
  bool operator()(const Frustum&) const { return parallel(axis, Vec3::UnitZ()); }
  bool operator()(const TriangleMesh&) const { return false; }
};
}  // namespace

bool is_rotation_symmetric(const Shape& shape, const Vec3& axis_local) { return std::visit(Symmetry{axis_local}, shape); }

std::optional<Vec3> symmetry_axis(const Shape& shape) {
  if (const auto* plane = std::get_if<InfinitePlane>(&shape)) return plane->normal.normalized();
  if (std::holds_alternative<Cylinder>(shape) || std::holds_alternative<Frustum>(shape)) return Vec3::UnitZ();
  return std::nullopt;
}

}  // namespace rollsim::dem::geometry
