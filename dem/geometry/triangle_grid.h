#pragma once
// A uniform grid over a mesh's triangles for O(1) candidate lookup: each triangle is listed in every
// cell its bounding box overlaps (compressed rows). A query visits the cells its range box overlaps and
// meets each triangle exactly once, in the first cell where the triangle's and the query's cell ranges
// intersect, so no per-query "seen" set (and no allocation) is needed.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/geometry/aabb.h"

namespace rollsim::dem::geometry {

class TriangleGrid {
 public:
  TriangleGrid() = default;
  // triangle_boxes: one box per triangle (local frame, m). cell_size_m <= 0 picks half the mean largest
  // box extent; either is grown where needed so there are at most about 64 cells and 32 list entries
  // per triangle.
  TriangleGrid(const std::vector<Aabb>& triangle_boxes, double cell_size_m);

  double cell_size() const { return cell_; }                      // m
  const std::array<std::int32_t, 3>& cells_per_axis() const { return n_; }
  std::size_t entry_count() const { return items_.size(); }        // triangle-cell pairs

  // Calls f(triangle_index) once for every triangle whose box overlaps the cube of half-side range_m
  // about centre (and possibly a few more, never fewer).
  template <class F>
  void for_each_candidate(const Vec3& centre, double range_m, F&& f) const {
    if (items_.empty() || !centre.allFinite() || !(range_m >= 0.0)) return;
    std::array<std::int32_t, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      const double l = std::floor((centre[a] - range_m - origin_[a]) * inv_cell_);
      const double h = std::floor((centre[a] + range_m - origin_[a]) * inv_cell_);
      if (h < 0.0 || l >= n_[a]) return;
      lo[a] = static_cast<std::int32_t>(std::max(l, 0.0));
      hi[a] = static_cast<std::int32_t>(std::min(h, static_cast<double>(n_[a] - 1)));
    }
    for (std::int32_t k = lo[2]; k <= hi[2]; ++k)
      for (std::int32_t j = lo[1]; j <= hi[1]; ++j)
        for (std::int32_t i = lo[0]; i <= hi[0]; ++i) {
          const std::size_t cell = (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
          for (std::int32_t e = cell_start_[cell]; e < cell_start_[cell + 1]; ++e) {
            const std::int32_t t = items_[static_cast<std::size_t>(e)];
            const auto& r = triangle_cells_[static_cast<std::size_t>(t)];  // lo xyz, hi xyz
            if (i == std::max(r[0], lo[0]) && j == std::max(r[1], lo[1]) && k == std::max(r[2], lo[2])) f(t);
          }
        }
  }

 private:
  Vec3 origin_ = Vec3::Zero();  // m, lower corner of cell (0, 0, 0)
  double cell_ = 1.0, inv_cell_ = 1.0;
  std::array<std::int32_t, 3> n_{0, 0, 0};
  std::vector<std::int32_t> cell_start_;                    // cells + 1
  std::vector<std::int32_t> items_;                         // triangle indices, cell by cell, ascending
  std::vector<std::array<std::int32_t, 6>> triangle_cells_;  // per triangle: cell range lo xyz, hi xyz
};

}  // namespace rollsim::dem::geometry
