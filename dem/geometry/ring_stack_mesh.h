#pragma once
// Meshing surfaces of revolution and their variants (rollers with ribs or lugs) as a stack of rings with
// the same number of points each, joined by quads, the end rings optionally closed by fans from the axis.
// Rings may coincide (a step such as a lug's end wall) and points may collapse (a cone's apex, a rib of
// zero height): identical points are welded and zero-area triangles dropped, so the result stays closed.
#include <cstdint>
#include <vector>

#include "dem/geometry/triangle_mesh.h"

namespace rollsim::dem::geometry {

struct RingStack {
  std::int32_t columns = 0;   // points per ring
  std::vector<Vec3> points;   // m; ring after ring (z not decreasing), each counter-clockwise about +z
  bool cap_first = false;     // close the first ring with a fan from (0, 0, z of its first point)
  bool cap_last = false;      // likewise the last ring

  std::int32_t ring_count() const { return columns > 0 ? static_cast<std::int32_t>(points.size()) / columns : 0; }
};

// Triangles face outwards. Throws std::invalid_argument for fewer than 3 columns, fewer than 2 rings or a
// point count that is not a whole number of rings.
TriangleMesh ring_stack_mesh(const RingStack& stack, double grid_cell_size_m = 0.0);

// Segments for an arc of radius_m spanning angle_rad whose chords stray at most chord_tolerance_m from it
// (the sagitta r (1 - cos(theta/2)) of each); at least 1, and at least 8 for a full circle.
std::int32_t arc_segments(double radius_m, double angle_rad, double chord_tolerance_m);
std::int32_t circle_segments(double radius_m, double chord_tolerance_m);

// Levels from z0 to z1 (both included) evenly spaced at most max_spacing_m apart: rings along a surface
// of revolution so that its triangles stay short (a good grid and a good Bullet mesh).
std::vector<double> axial_levels(double z0_m, double z1_m, double max_spacing_m);

}  // namespace rollsim::dem::geometry
