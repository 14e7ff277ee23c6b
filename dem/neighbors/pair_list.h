#pragma once
// The half neighbour list (each pair once, i < j) in compressed rows, with each pair's contact history.
// The force loop (dem/contact/contact_forces.cpp) scatters each pair's force onto both particles in row order, in
// blocks of rows per thread; the force slots hold the results of the pairs that reach into a later block,
// which that block adds first. The sum on every particle is made in one fixed order, so the result does not
// depend on the number of threads.
#include <numeric>
#include <vector>

#include "dem/neighbors/pair_histories.h"
#include "dem/types.h"

namespace rollsim::dem {

struct PairList {
  // structure (rebuilt with the neighbour list)
  std::vector<std::int32_t> row_start;  // N+1: pairs of particle i are [row_start[i], row_start[i+1])
  std::vector<ParticleIndex> partner;   // j of each pair, j > i, increasing within a row
  std::vector<std::int32_t> col_start;  // N+1: transpose, pairs in which p is the partner
  std::vector<std::int32_t> col_pair;   // pair indices, increasing within a column
  std::vector<double> r_star;           // m, effective radius r_i r_j / (r_i + r_j), fixed for the pair
  std::vector<double> m_star;           // kg, effective mass, fixed for the pair
  // state carried across steps
  PairHistories history;  // the slots the law keeps (dem/neighbors/pair_histories.h)
  std::vector<std::uint8_t> touching;  // 1: in contact at the last force evaluation
  // per-step results of the pairs that cross a thread block boundary only (a few per cent of them, none on one
  // thread): kept by the block that evaluates them, in its own list, and found through cross_slot, so that the
  // other pairs carry 4 bytes for it instead of the 72 of three vectors
  struct CrossResults {
    std::vector<Vec3> force_on_i;   // N, on i; j receives the opposite
    std::vector<Vec3> torque_on_i;  // N m
    std::vector<Vec3> torque_on_j;  // N m
    std::vector<double> rolling_bound_i, rolling_bound_j;  // N m, ContactResult's
    void clear() {
      force_on_i.clear(), torque_on_i.clear(), torque_on_j.clear(), rolling_bound_i.clear(), rolling_bound_j.clear();
    }
    std::int32_t push(const Vec3& f, const Vec3& ti, const Vec3& tj, double bi, double bj) {
      force_on_i.push_back(f), torque_on_i.push_back(ti), torque_on_j.push_back(tj);
      rolling_bound_i.push_back(bi), rolling_bound_j.push_back(bj);
      return static_cast<std::int32_t>(force_on_i.size() - 1);
    }
  };
  std::vector<CrossResults> cross;  // one per thread block of the force loop
  // per pair: slot * blocks + block of its kept result in `cross`; written this step only for the cross pairs in
  // touch, and read only for those
  std::vector<std::int32_t> cross_slot;

  size_t size() const { return partner.size(); }
  void resize_pairs(size_t n) {
    partner.resize(n);
    r_star.resize(n);
    m_star.resize(n);
    history.resize(n);
    touching.resize(n);
    cross_slot.resize(n);
  }
  // The transpose from the rows (pairs in which a particle is the partner), increasing pair index within each
  // column, for n particles.
  void build_columns(size_t n) {
    col_start.assign(n + 1, 0);
    for (ParticleIndex j : partner) ++col_start[static_cast<size_t>(j) + 1];
    std::partial_sum(col_start.begin(), col_start.end(), col_start.begin());
    col_pair.resize(partner.size());
    std::vector<std::int32_t> fill(col_start.begin(), col_start.end() - 1);
    for (size_t k = 0; k < partner.size(); ++k)
      col_pair[static_cast<size_t>(fill[static_cast<size_t>(partner[k])]++)] = static_cast<std::int32_t>(k);
  }
  // Count of pairs in contact during the last force evaluation.
  size_t touching_count() const {
    size_t c = 0;
    for (auto t : touching) c += t;
    return c;
  }
};

}  // namespace rollsim::dem
