#include "dem/memory_footprint.h"

#include <vector>

namespace rollsim::dem {

namespace {

template <class... Vectors>
std::size_t capacity_bytes(const Vectors&... v) {
  return ((v.capacity() * sizeof(typename Vectors::value_type)) + ... + 0);
}

}  // namespace

MemoryFootprint memory_footprint(const State& s) {
  MemoryFootprint m;
  s.particles.for_each_array([&](const auto& a) { m.particles += capacity_bytes(a); });
  const PairList& pl = s.pairs;
  m.pairs = capacity_bytes(pl.row_start, pl.partner, pl.col_start, pl.col_pair, pl.r_star, pl.m_star, pl.touching,
                           pl.cross_slot) +
            pl.history.capacity_bytes();
  for (const PairList::CrossResults& c : pl.cross) m.pairs += capacity_bytes(c.force_on_i, c.torque_on_i, c.torque_on_j);
  const WallContactList& wc = s.wall_contacts;
  m.wall_contacts = capacity_bytes(wc.row_start, wc.wall, wc.feature, wc.history, wc.touching, wc.force_on_wall,
                                   wc.contact_point, wc.couple_on_wall);
  const BondList& b = s.bonds;
  b.for_each_array([&](const auto& a) { m.bonds += capacity_bytes(a); });
  m.bonds += capacity_bytes(b.row_start, b.entry_bond, b.entry_sign);  // the per-particle index
  const ClumpList& c = s.clumps;
  m.clumps = capacity_bytes(c.mass, c.principal_inertia, c.position, c.orientation, c.velocity, c.angular_momentum,
                            c.force, c.torque, c.body, c.member_start, c.member, c.member_offset);
  return m;
}

}  // namespace rollsim::dem
