#include "dem/geometry/triangle_grid.h"

#include <limits>
#include <stdexcept>

namespace rollsim::dem::geometry {

TriangleGrid::TriangleGrid(const std::vector<Aabb>& boxes, double cell_size_m) {
  if (boxes.empty()) return;
  if (boxes.size() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
    throw std::invalid_argument("TriangleGrid: too many triangles");
  Aabb all;
  double mean_extent = 0.0;
  for (const Aabb& b : boxes) {
    all.extend(b.lower);
    all.extend(b.upper);
    mean_extent += (b.upper - b.lower).maxCoeff();
  }
  mean_extent /= static_cast<double>(boxes.size());
  const Vec3 size = all.upper - all.lower;
  const double span = std::max(size.maxCoeff(), std::numeric_limits<double>::min());
  // Half a typical triangle: a particle-sized query then meets a few triangles, not a dozen. A flat
  // mesh still gets one layer of cells of finite size.
  double cell = cell_size_m > 0.0 ? cell_size_m : std::max(0.5 * mean_extent, span / 256.0);
  cell = std::max(cell, span * 1e-6);
  const double tri_count = static_cast<double>(boxes.size());

  const auto cells_along = [&](double extent, double c) { return std::max(1.0, std::ceil(extent / c * (1.0 + 1e-12))); };
  for (;;) {
    const double cells = cells_along(size.x(), cell) * cells_along(size.y(), cell) * cells_along(size.z(), cell);
    double entries = 0.0;
    for (const Aabb& b : boxes) {
      double e = 1.0;
      for (int a = 0; a < 3; ++a) e *= std::floor((b.upper[a] - all.lower[a]) / cell) - std::floor((b.lower[a] - all.lower[a]) / cell) + 1.0;
      entries += e;
    }
    if (cells <= 64.0 * tri_count + 4096.0 && entries <= 32.0 * tri_count + 64.0) break;
    cell *= 1.5;
  }
  cell_ = cell;
  inv_cell_ = 1.0 / cell;
  origin_ = all.lower;
  for (int a = 0; a < 3; ++a) n_[a] = static_cast<std::int32_t>(cells_along(size[a], cell));

  const auto index = [&](double x, int a) {
    const double i = std::floor((x - origin_[a]) * inv_cell_);
    return static_cast<std::int32_t>(std::clamp(i, 0.0, static_cast<double>(n_[a] - 1)));
  };
  triangle_cells_.resize(boxes.size());
  const std::size_t cell_count = static_cast<std::size_t>(n_[0]) * n_[1] * n_[2];
  cell_start_.assign(cell_count + 1, 0);
  for (std::size_t t = 0; t < boxes.size(); ++t) {
    auto& r = triangle_cells_[t];
    for (int a = 0; a < 3; ++a) {
      r[static_cast<std::size_t>(a)] = index(boxes[t].lower[a], a);
      r[static_cast<std::size_t>(a) + 3] = index(boxes[t].upper[a], a);
    }
    for (std::int32_t k = r[2]; k <= r[5]; ++k)
      for (std::int32_t j = r[1]; j <= r[4]; ++j)
        for (std::int32_t i = r[0]; i <= r[3]; ++i) ++cell_start_[(static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i + 1];
  }
  for (std::size_t c = 0; c < cell_count; ++c) cell_start_[c + 1] += cell_start_[c];
  items_.resize(static_cast<std::size_t>(cell_start_.back()));
  std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t t = 0; t < boxes.size(); ++t) {
    const auto& r = triangle_cells_[t];
    for (std::int32_t k = r[2]; k <= r[5]; ++k)
      for (std::int32_t j = r[1]; j <= r[4]; ++j)
        for (std::int32_t i = r[0]; i <= r[3]; ++i)
          items_[static_cast<std::size_t>(fill[(static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i]++)] =
              static_cast<std::int32_t>(t);
  }
}

}  // namespace rollsim::dem::geometry
