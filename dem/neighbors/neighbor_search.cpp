#include "dem/neighbors/neighbor_search.h"
#include "dem/parallel.h"

#include <omp.h>

#include <algorithm>
#include <limits>
#include <numeric>

namespace rollsim::dem {

double wall_surface_displacement(const Wall& wall, const WallState& s) {
  const double translation = (s.position - s.position_at_build).norm();
  const double angle = s.orientation.angularDistance(s.orientation_at_build);
  if (angle == 0.0) return translation;
  // The turn since the build in the shape's frame at the build, d = q0^-1 q, split into a twist about the
  // shape's symmetry axis (which moves no surface point) followed by a swing: only the swing moves the
  // surface, by at most its angle times the bounding radius. A driven roller on a pitching frame spins
  // fast about its axis and swings very little, so it needs a rebuild only for the swing.
  double moving_angle = angle;
  if (const auto axis = geometry::symmetry_axis(wall.shape)) {
    const Quat d = (s.orientation_at_build.conjugate() * s.orientation).normalized();
    const Vec3 v(d.x(), d.y(), d.z());
    const Vec3 along = v.dot(*axis) * *axis;
    const double twist_norm = std::hypot(d.w(), along.norm());
    if (twist_norm > 1e-12) {
      const Quat twist(d.w() / twist_norm, along.x() / twist_norm, along.y() / twist_norm, along.z() / twist_norm);
      const Quat swing = d * twist.conjugate();
      moving_angle = 2.0 * std::acos(std::min(1.0, std::abs(swing.w())));
    }
    if (moving_angle <= 1e-15) return translation;
  }
  return translation + moving_angle * geometry::bounding_radius(wall.shape);
}

bool NeighborSearch::needs_rebuild(const Particles& p, const std::vector<Wall>& walls,
                                   const std::vector<WallState>& ws) const {
  if (position_at_build_.size() != p.size()) return true;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  double max_sq = 0.0;
#pragma omp parallel for reduction(max : max_sq) schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t i = 0; i < n; ++i) {
    const double d = (p.position[static_cast<size_t>(i)] - position_at_build_[static_cast<size_t>(i)]).squaredNorm();
    max_sq = std::max(max_sq, d);
  }
  return needs_rebuild(std::sqrt(max_sq), walls, ws);
}

bool NeighborSearch::needs_rebuild(double particle_move, const std::vector<Wall>& walls,
                                   const std::vector<WallState>& ws) const {
  if (2.0 * particle_move > skin_) return true;
  for (size_t w = 0; w < walls.size(); ++w)
    if (particle_move + wall_surface_displacement(walls[w], ws[w]) > skin_) return true;
  return false;
}

const std::vector<ParticleIndex>& NeighborSearch::rebuild(Particles& p, PairList& pairs,
                                                          WallContactList& wall_contacts,
                                                          const std::vector<Wall>& walls,
                                                          std::vector<WallState>& ws, std::int64_t step) {
  const size_t n = p.size();
  double r_max = 0.0;
  for (double r : p.radius) r_max = std::max(r_max, r);
  // The particles' bounding box inside the domain: the grid covers it, not the whole domain. A domain left
  // roomy for what may fly out (the stacking box's is 3 x 2.35 x 1.1 m around a 0.4 m box) made 30 mm cells
  // under the cell-count cap below where the spheres need 11 mm, and each pair search scanned twenty times
  // the candidates it needs. Positions only (not the thread count) decide it, so the order stays the same.
  Vec3 x_min = Vec3::Constant(std::numeric_limits<double>::infinity()), x_max = -x_min;
  for (const Vec3& x : p.position) {
    x_min = x_min.cwiseMin(x);
    x_max = x_max.cwiseMax(x);
  }
  Vec3 box_lo = lo_, box_hi = hi_;
  if (n > 0 && x_min.allFinite() && x_max.allFinite()) {  // a NaN position: the whole domain, as before
    box_lo = x_min.cwiseMax(lo_).cwiseMin(hi_);
    box_hi = x_max.cwiseMin(hi_).cwiseMax(box_lo);
  }
  // The axis the particles spread furthest along becomes the slowest in cell order (see CellGrid::reset): a
  // bed 0.5 x 0.25 m wide and 0.16 m deep was split across its depth, at a face 3.2 times the one across its
  // length, and the pairs across that face are the ones the threads share (+8 % on 2 threads). Only where the
  // force loop may run on several threads (n >= kParallelMinItems, whatever the thread count, so that the order
  // never depends on it); a smaller set runs on one thread, where the order need only keep neighbours close,
  // and keeps z.
  int slowest_axis = 2;
  if (static_cast<long>(n) >= kParallelMinItems) {
    const Vec3 spread = box_hi - box_lo;  // a particle outside: no further than the domain
    for (int a = 0; a < 2; ++a)
      if (spread[a] > spread[slowest_axis]) slowest_axis = a;
  }
  // Cells at least one interaction range wide; in a large, sparse box they grow further so the grid stays
  // within 64 cells per particle (memory and clearing time O(N), not O(box volume): 256 B per particle at most,
  // a dense bed's box needs about one cell per particle). 64 and not fewer: one fine rolled 1.6 m from the
  // stacking box stretches the box to 2 x 1 x 0.5 m, and at 8 cells per particle its cells were 15 mm, not the
  // 11 mm the spheres need (2.4 times the candidates to check); at 64 a sphere 4 m off still leaves 11 mm.
  const double reach = skin_ + extra_;  // beyond r_i + r_j
  const double min_cell = std::max(2.0 * r_max + reach, 1e-9);
  const Vec3 extent = (box_hi - box_lo).cwiseMax(Vec3::Constant(min_cell));
  const double volume = extent.prod();
  const double max_cells = std::min(std::max(4096.0, 64.0 * static_cast<double>(n)), 1.0e9);  // int cell indices
  const double sparse_size = std::cbrt(volume / max_cells);
  grid_.reset(box_lo, box_lo + extent, std::max(min_cell, sparse_size), slowest_axis);

  // Stage 1: bin the particles (counting sort by cell; stable, so the order is deterministic).
  const int cells = grid_.cell_count();
  cell_of_.resize(n);
  outside_.clear();
  cell_start_.assign(static_cast<size_t>(cells) + 1, 0);
  for (size_t i = 0; i < n; ++i) {
    const Vec3& x = p.position[i];
    // a NaN compares false with everything: !(x >= lo && x <= hi) catches it
    const bool inside = (x.array() >= lo_.array()).all() && (x.array() <= hi_.array()).all();
    if (!inside) outside_.push_back(static_cast<ParticleIndex>(i));
    cell_of_[i] = grid_.index_of(x);
  }
  // Removal: the particles outside, and the whole of any rigid clump one of them belongs to (a clump is one
  // body); they get no cell and so no new index. A NaN position is not removed: it is a blow-up to report.
  std::vector<std::uint8_t> removed;
  if (remove_outside_ && !outside_.empty()) {
    removed.assign(n, 0);
    std::vector<std::int32_t> clumps_out;
    for (const ParticleIndex i : outside_) {
      if (!p.position[static_cast<size_t>(i)].allFinite()) continue;
      removed[static_cast<size_t>(i)] = 1;
      if (p.clump[static_cast<size_t>(i)] >= 0) clumps_out.push_back(p.clump[static_cast<size_t>(i)]);
    }
    std::sort(clumps_out.begin(), clumps_out.end());
    for (size_t i = 0; i < n; ++i)
      if (p.clump[i] >= 0 && std::binary_search(clumps_out.begin(), clumps_out.end(), p.clump[i])) removed[i] = 1;
    std::vector<ParticleIndex> still_outside;
    for (const ParticleIndex i : outside_)
      if (!removed[static_cast<size_t>(i)]) still_outside.push_back(i);
    outside_.swap(still_outside);
  }
  size_t kept = 0;
  for (size_t i = 0; i < n; ++i) {
    if (!removed.empty() && removed[i]) continue;
    ++cell_start_[static_cast<size_t>(cell_of_[i]) + 1];
    ++kept;
  }
  std::partial_sum(cell_start_.begin(), cell_start_.end(), cell_start_.begin());
  order_.resize(kept);
  {
    std::vector<std::int32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (size_t i = 0; i < n; ++i) {
      if (!removed.empty() && removed[i]) continue;
      order_[static_cast<size_t>(fill[static_cast<size_t>(cell_of_[i])]++)] = static_cast<ParticleIndex>(i);
    }
  }
  stats_.removed += static_cast<std::int64_t>(n - kept);

  // Stage 2: put the particles in cell order, so a cell's particles are contiguous.
  p.permute(order_);
  for (auto& idx : outside_) {
    // outside_ was recorded in old indices: map to new ones for the caller
    idx = static_cast<ParticleIndex>(std::find(order_.begin(), order_.end(), idx) - order_.begin());
  }

  // Stage 3: pair and wall candidates, carrying the histories over.
  PairList old_pairs = std::move(pairs);
  pairs = PairList{};
  build_pairs(p, pairs, old_pairs, order_);
  WallContactList old_walls = std::move(wall_contacts);
  wall_contacts = WallContactList{};
  build_wall_candidates(p, wall_contacts, old_walls, walls, ws, order_);

  position_at_build_ = p.position;
  for (auto& s : ws) {
    s.position_at_build = s.position;
    s.orientation_at_build = s.orientation;
  }
  ++stats_.rebuilds;
  stats_.last_rebuild_step = step;
  return order_;
}

void NeighborSearch::build_pairs(const Particles& p, PairList& pairs, const PairList& old,
                                 const std::vector<ParticleIndex>& order) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  const auto& dims = grid_.dims();
  // Old histories are addressed by old indices: row (min) then partner (max).
  auto old_history = [&](ParticleIndex a_old, ParticleIndex b_old, ContactHistory& out, std::uint8_t& touching) {
    if (old.row_start.empty()) return false;
    const bool flipped = a_old > b_old;
    const ParticleIndex lo = flipped ? b_old : a_old, hi = flipped ? a_old : b_old;
    const auto first = old.partner.begin() + old.row_start[static_cast<size_t>(lo)];
    const auto last = old.partner.begin() + old.row_start[static_cast<size_t>(lo) + 1];
    const auto it = std::lower_bound(first, last, hi);
    if (it == last || *it != hi) return false;
    out = old.history.get(static_cast<size_t>(it - old.partner.begin()));
    touching = old.touching[static_cast<size_t>(it - old.partner.begin())];
    if (flipped) out.flip();
    return true;
  };

  const double reach = skin_ + extra_;
  // Two passes over the same stencil (count, then fill) give compressed rows without locks.
  auto for_each_candidate = [&](std::int64_t i, auto&& visit) {
    const Vec3& xi = p.position[static_cast<size_t>(i)];
    const double ri = p.radius[static_cast<size_t>(i)];
    const std::int32_t ci = p.clump[static_cast<size_t>(i)];
    const auto c = grid_.coords(xi);
    const auto& ax = grid_.axes();
    // loops from the slowest axis to the fastest, each in increasing order, visit cells in increasing index:
    // partners come out sorted
    std::array<int, 3> nc{};
    for (int d2 = -1; d2 <= 1; ++d2) {
      nc[ax[2]] = c[ax[2]] + d2;
      if (nc[ax[2]] < 0 || nc[ax[2]] >= dims[ax[2]]) continue;
      for (int d1 = -1; d1 <= 1; ++d1) {
        nc[ax[1]] = c[ax[1]] + d1;
        if (nc[ax[1]] < 0 || nc[ax[1]] >= dims[ax[1]]) continue;
        for (int d0 = -1; d0 <= 1; ++d0) {
          nc[ax[0]] = c[ax[0]] + d0;
          if (nc[ax[0]] < 0 || nc[ax[0]] >= dims[ax[0]]) continue;
          const int cell = grid_.index(nc);
          const std::int32_t begin = std::max<std::int32_t>(cell_start_[static_cast<size_t>(cell)],
                                                            static_cast<std::int32_t>(i + 1));
          const std::int32_t end = cell_start_[static_cast<size_t>(cell) + 1];
          for (std::int32_t j = begin; j < end; ++j) {
            if (ci >= 0 && p.clump[static_cast<size_t>(j)] == ci) continue;  // one rigid clump: no contact
            const double cut = ri + p.radius[static_cast<size_t>(j)] + reach;
            if ((xi - p.position[static_cast<size_t>(j)]).squaredNorm() < cut * cut) visit(j);
          }
        }
      }
    }
  };

  pairs.history.keep_as(old.history);  // the law's slots, as before the rebuild
  pairs.row_start.assign(static_cast<size_t>(n) + 1, 0);
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t i = 0; i < n; ++i) {
    std::int32_t count = 0;
    for_each_candidate(i, [&](std::int32_t) { ++count; });
    pairs.row_start[static_cast<size_t>(i) + 1] = count;
  }
  std::partial_sum(pairs.row_start.begin(), pairs.row_start.end(), pairs.row_start.begin());
  pairs.resize_pairs(static_cast<size_t>(pairs.row_start.back()));
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t i = 0; i < n; ++i) {
    std::int32_t k = pairs.row_start[static_cast<size_t>(i)];
    const ParticleIndex i_old = order[static_cast<size_t>(i)];
    for_each_candidate(i, [&](std::int32_t j) {
      pairs.partner[static_cast<size_t>(k)] = j;
      const size_t jj = static_cast<size_t>(j), ii = static_cast<size_t>(i);
      pairs.r_star[static_cast<size_t>(k)] = p.radius[ii] * p.radius[jj] / (p.radius[ii] + p.radius[jj]);
      pairs.m_star[static_cast<size_t>(k)] = pair_reduced_mass(p.inv_mass[ii], p.inv_mass[jj]);
      ContactHistory h;
      std::uint8_t touching = 0;
      if (!old_history(i_old, order[static_cast<size_t>(j)], h, touching)) h = ContactHistory{};
      pairs.history.set(static_cast<size_t>(k), h);
      pairs.touching[static_cast<size_t>(k)] = touching;
      ++k;
    });
  }

  pairs.build_columns(static_cast<size_t>(n));
}

void NeighborSearch::build_wall_candidates(const Particles& p, WallContactList& wc, const WallContactList& old,
                                           const std::vector<Wall>& walls, const std::vector<WallState>& ws,
                                           const std::vector<ParticleIndex>& order) {
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  // Per particle, the (wall, feature) pairs within r + skin, in increasing (wall, feature) order.
  std::vector<std::vector<std::pair<std::int32_t, std::int32_t>>> found(static_cast<size_t>(n));
#pragma omp parallel if (n >= kParallelMinItems)
  {
    std::vector<geometry::SurfacePoint> points;
#pragma omp for schedule(static)
    for (std::int64_t i = 0; i < n; ++i) {
      auto& mine = found[static_cast<size_t>(i)];
      for (size_t w = 0; w < walls.size(); ++w) {
        points.clear();
        const Vec3 local = ws[w].to_local(p.position[static_cast<size_t>(i)]);
        const double range = p.radius[static_cast<size_t>(i)] + (skin_ + extra_);
        geometry::collect_surface_points(walls[w].shape, local, range, points, /*deduplicate=*/false);
        for (const auto& sp : points) mine.emplace_back(static_cast<std::int32_t>(w), sp.feature);
      }
      std::sort(mine.begin(), mine.end());
      mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    }
  }
  wc.row_start.assign(static_cast<size_t>(n) + 1, 0);
  for (std::int64_t i = 0; i < n; ++i)
    wc.row_start[static_cast<size_t>(i) + 1] =
        wc.row_start[static_cast<size_t>(i)] + static_cast<std::int32_t>(found[static_cast<size_t>(i)].size());
  wc.resize_entries(static_cast<size_t>(wc.row_start.back()));
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t i = 0; i < n; ++i) {
    const ParticleIndex i_old = order[static_cast<size_t>(i)];
    std::int32_t k = wc.row_start[static_cast<size_t>(i)];
    for (const auto& [w, f] : found[static_cast<size_t>(i)]) {
      wc.wall[static_cast<size_t>(k)] = w;
      wc.feature[static_cast<size_t>(k)] = f;
      ContactHistory h;
      std::uint8_t touching = 0;
      if (!old.row_start.empty()) {
        for (std::int32_t q = old.row_start[static_cast<size_t>(i_old)]; q < old.row_start[static_cast<size_t>(i_old) + 1];
             ++q)
          if (old.wall[static_cast<size_t>(q)] == w && old.feature[static_cast<size_t>(q)] == f) {
            h = old.history[static_cast<size_t>(q)];
            touching = old.touching[static_cast<size_t>(q)];
            break;
          }
      }
      wc.history[static_cast<size_t>(k)] = h;
      wc.touching[static_cast<size_t>(k)] = touching;
      ++k;
    }
  }
}

}  // namespace rollsim::dem
