#include "dem/geometry/ring_stack_mesh.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/geometry/mesh_cleanup.h"

namespace rollsim::dem::geometry {

TriangleMesh ring_stack_mesh(const RingStack& stack, double grid_cell_size_m) {
  const std::int32_t n = stack.columns;
  if (n < 3 || stack.points.size() % static_cast<std::size_t>(n) != 0 || stack.ring_count() < 2)
    throw std::invalid_argument("ring_stack_mesh needs at least 3 columns and 2 whole rings");
  const std::int32_t rings = stack.ring_count();
  std::vector<Vec3> vertices = stack.points;
  std::vector<Triangle> triangles;
  triangles.reserve(static_cast<std::size_t>(2 * n * rings + 2 * n));
  const auto at = [n](std::int32_t ring, std::int32_t col) { return ring * n + (col % n); };
  for (std::int32_t k = 0; k + 1 < rings; ++k)
    for (std::int32_t j = 0; j < n; ++j) {
      const std::int32_t a = at(k, j), b = at(k, j + 1), c = at(k + 1, j + 1), d = at(k + 1, j);
      triangles.push_back({a, b, c});
      triangles.push_back({a, c, d});
    }
  const auto cap = [&](std::int32_t ring, bool top) {
    const std::int32_t centre = static_cast<std::int32_t>(vertices.size());
    vertices.emplace_back(0.0, 0.0, stack.points[static_cast<std::size_t>(at(ring, 0))].z());
    for (std::int32_t j = 0; j < n; ++j) {
      if (top)
        triangles.push_back({centre, at(ring, j), at(ring, j + 1)});
      else
        triangles.push_back({centre, at(ring, j + 1), at(ring, j)});
    }
  };
  if (stack.cap_first) cap(0, false);
  if (stack.cap_last) cap(rings - 1, true);
  clean_triangle_soup(vertices, triangles);
  return TriangleMesh(std::move(vertices), std::move(triangles), grid_cell_size_m);
}

std::int32_t arc_segments(double radius_m, double angle_rad, double chord_tolerance_m) {
  if (!(chord_tolerance_m > 0.0)) throw std::invalid_argument("chord tolerance must be positive");
  if (!(radius_m > 0.0) || !(angle_rad > 0.0)) return 1;
  // Largest angle per chord: r (1 - cos(theta / 2)) = tolerance.
  const double step = chord_tolerance_m >= radius_m ? std::numbers::pi : 2.0 * std::acos(1.0 - chord_tolerance_m / radius_m);
  return std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil(angle_rad / step - 1e-9)));
}

std::int32_t circle_segments(double radius_m, double chord_tolerance_m) {
  return std::max<std::int32_t>(8, arc_segments(radius_m, 2.0 * std::numbers::pi, chord_tolerance_m));
}

std::vector<double> axial_levels(double z0_m, double z1_m, double max_spacing_m) {
  if (!(z1_m > z0_m) || !(max_spacing_m > 0.0)) throw std::invalid_argument("axial_levels needs z1 > z0 and a positive spacing");
  const std::int32_t bands = std::max<std::int32_t>(1, static_cast<std::int32_t>(std::ceil((z1_m - z0_m) / max_spacing_m - 1e-9)));
  std::vector<double> z(static_cast<std::size_t>(bands) + 1);
  for (std::int32_t i = 0; i <= bands; ++i) z[static_cast<std::size_t>(i)] = z0_m + (z1_m - z0_m) * i / bands;
  z.back() = z1_m;
  return z;
}

}  // namespace rollsim::dem::geometry
