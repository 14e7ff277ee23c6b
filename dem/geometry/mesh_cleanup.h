#pragma once
// Turning a triangle soup (as STL stores it: every triangle with its own three corners) into a mesh the
// contact and mass code can trust: identical corners welded, zero-area and repeated triangles removed,
// unused vertices dropped. Every change is counted so the loader can report it.
#include <cstdint>
#include <vector>

#include "dem/geometry/triangle_mesh.h"

namespace rollsim::dem::geometry {

// Zero area, to round-off: |ab x ac| <= 1e-12 * (longest edge)^2, or a repeated corner.
bool is_degenerate_triangle(const Vec3& a, const Vec3& b, const Vec3& c);

struct MeshCleanupReport {
  std::int32_t welded_vertices = 0;          // vertices merged into an identical earlier one
  std::int32_t degenerate_triangles = 0;     // removed: zero area or a repeated index
  std::int32_t duplicate_triangles = 0;      // removed: the same three vertices as an earlier triangle
  std::int32_t unused_vertices = 0;          // removed: referenced by no triangle that is left
};

// Cleans in place; triangles keep their order and orientation. Throws std::invalid_argument for an index
// out of range or a non-finite vertex used by a triangle.
MeshCleanupReport clean_triangle_soup(std::vector<Vec3>& vertices, std::vector<Triangle>& triangles);

}  // namespace rollsim::dem::geometry
