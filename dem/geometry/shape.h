#pragma once
// A wall's shape: one of the analytic surfaces or a triangle mesh, as a closed set of value types. The
// solver can dispatch once per wall (std::visit over a loop of particles) or per query through the
// overloads below; neither needs a virtual call.
#include <optional>
#include <variant>
#include <vector>

#include "dem/geometry/box.h"
#include "dem/geometry/cylinder.h"
#include "dem/geometry/frustum.h"
#include "dem/geometry/infinite_plane.h"
#include "dem/geometry/rectangle_plate.h"
#include "dem/geometry/triangle_mesh.h"

namespace rollsim::dem::geometry {

using Shape = std::variant<InfinitePlane, RectanglePlate, Box, Cylinder, Frustum, TriangleMesh>;

// Appends the contacts within range_m of centre (local frame) to out; see each shape's header.
inline void collect_surface_points(const Shape& shape, const Vec3& centre_local, double range_m,
                                   std::vector<SurfacePoint>& out, bool deduplicate = true) {
  std::visit([&](const auto& s) { collect_surface_points(s, centre_local, range_m, out, deduplicate); }, shape);
}

Aabb bounding_box(const Shape& shape);     // local frame
double bounding_radius(const Shape& shape);  // m, about the local origin; +infinity for a plane

// Whether turning the shape about axis_local (through the local origin) leaves its surface in place:
// a cylinder or frustum about its own axis, a plane about its normal. A spinning roller then needs no
// neighbour-list rebuild for its spin.
bool is_rotation_symmetric(const Shape& shape, const Vec3& axis_local);

// The axis (unit, local frame, through the local origin) about which the shape is rotation symmetric:
// local z of a cylinder or frustum, a plane's normal; nullopt for the others.
std::optional<Vec3> symmetry_axis(const Shape& shape);

}  // namespace rollsim::dem::geometry
