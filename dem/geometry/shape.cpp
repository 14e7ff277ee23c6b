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
// through the origin, which is the axis the caller's rotation passes through. Every other shape (a new one
// included, unless it adds its line here) has no such axis.
struct SymmetryAxis {
  std::optional<Vec3> operator()(const InfinitePlane& p) const { return p.normal.normalized(); }
  std::optional<Vec3> operator()(const Cylinder&) const { return Vec3::UnitZ(); }
  std::optional<Vec3> operator()(const Frustum&) const { return Vec3::UnitZ(); }
  template <class OtherShape>
  std::optional<Vec3> operator()(const OtherShape&) const {
    return std::nullopt;
  }
};
}  // namespace

std::optional<Vec3> symmetry_axis(const Shape& shape) { return std::visit(SymmetryAxis{}, shape); }

bool is_rotation_symmetric(const Shape& shape, const Vec3& axis_local) {
  const std::optional<Vec3> axis = symmetry_axis(shape);
  return axis && parallel(axis_local, *axis);
}

}  // namespace rollsim::dem::geometry
