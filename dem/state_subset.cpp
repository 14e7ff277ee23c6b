#include "dem/state_subset.h"

#include <limits>
#include <numeric>
#include <set>
#include <stdexcept>

namespace rollsim::dem {

namespace {

// The wall contacts of the rows `rows` (old particle indices, in the new order) with walls below wall_count, with
// their histories; this step's forces zeroed.
WallContactList select_wall_contacts(const WallContactList& wc, const std::vector<ParticleIndex>& rows,
                                     std::size_t wall_count) {
  WallContactList out;
  out.row_start.assign(rows.size() + 1, 0);
  for (size_t k = 0; k < rows.size(); ++k) {
    const auto i = static_cast<size_t>(rows[k]);
    for (auto e = wc.row_start[i]; e < wc.row_start[i + 1]; ++e) {
      const auto ee = static_cast<size_t>(e);
      if (static_cast<std::size_t>(wc.wall[ee]) >= wall_count) continue;
      out.wall.push_back(wc.wall[ee]);
      out.feature.push_back(wc.feature[ee]);
      out.history.push_back(wc.history[ee]);
      out.touching.push_back(wc.touching[ee]);
    }
    out.row_start[k + 1] = static_cast<std::int32_t>(out.wall.size());
  }
  out.force_on_wall.assign(out.wall.size(), Vec3::Zero());
  out.contact_point.assign(out.wall.size(), Vec3::Zero());
  out.couple_on_wall.assign(out.wall.size(), Vec3::Zero());
  return out;
}

}  // namespace

std::vector<ParticleIndex> with_whole_bodies(const Particles& p, const std::vector<ParticleIndex>& keep) {
  std::set<std::int32_t> bodies;
  for (ParticleIndex k : keep)
    if (p.body[static_cast<size_t>(k)] >= 0) bodies.insert(p.body[static_cast<size_t>(k)]);
  std::vector<char> chosen(p.size(), 0);
  for (ParticleIndex k : keep) chosen[static_cast<size_t>(k)] = 1;
  std::vector<ParticleIndex> out;
  for (size_t i = 0; i < p.size(); ++i)
    if (chosen[i] || (p.body[i] >= 0 && bodies.count(p.body[i]) > 0)) out.push_back(static_cast<ParticleIndex>(i));
  return out;
}

State state_subset(const State& s, const std::vector<ParticleIndex>& keep) {
  const Particles& p = s.particles;
  std::vector<ParticleIndex> new_index(p.size(), -1);
  for (size_t k = 0; k < keep.size(); ++k) {
    const auto i = static_cast<size_t>(keep[k]);
    if (i >= p.size() || (k > 0 && keep[k] <= keep[k - 1])) throw std::invalid_argument("state subset: indices must increase and exist");
    new_index[i] = static_cast<ParticleIndex>(k);
  }
  State out;
  out.time_s = s.time_s;
  out.step = s.step;
  // every particle array, as Particles lists them (a subset that named them one by one here missed the rolling bound
  // when it came, and the penetrometer's column crashed at its first neighbour rebuild)
  Particles& q = out.particles;
  q = p;
  q.permute(keep);

  // bonds with both ends kept, their carried state with them (indices stay i < j: keep is increasing)
  const BondList& b = s.bonds;
  BondList& nb = out.bonds;
  for (size_t k = 0; k < b.size(); ++k) {
    const ParticleIndex i = new_index[static_cast<size_t>(b.i[k])], j = new_index[static_cast<size_t>(b.j[k])];
    if (i < 0 || j < 0) continue;
    nb.add(i, j, b.overburden_stress_Pa[k]);
    nb.normal_force.back() = b.normal_force[k];
    nb.shear_force.back() = b.shear_force[k];
    nb.twist_moment.back() = b.twist_moment[k];
    nb.bending_moment.back() = b.bending_moment[k];
    nb.plastic_displacement_m.back() = b.plastic_displacement_m[k];
  }
  nb.formed = b.formed;
  nb.broken_total = b.broken_total;
  nb.index(q.size());

  // the contacts between kept particles and their histories (tangential springs, JKR contacts held), and the kept
  // particles' wall contacts: the part goes on from them rather than from fresh contacts. Kept indices increase
  // with the old ones, so each row stays sorted by partner.
  const PairList& pl = s.pairs;
  if (pl.row_start.size() == p.size() + 1) {
    PairList& np = out.pairs;
    np.row_start.assign(q.size() + 1, 0);
    for (size_t k = 0; k < keep.size(); ++k) {
      const auto i = static_cast<size_t>(keep[k]);
      for (auto e = pl.row_start[i]; e < pl.row_start[i + 1]; ++e) {
        const ParticleIndex j = new_index[static_cast<size_t>(pl.partner[static_cast<size_t>(e)])];
        if (j < 0) continue;
        const auto ee = static_cast<size_t>(e);
        np.partner.push_back(j);
        np.r_star.push_back(pl.r_star[ee]);
        np.m_star.push_back(pl.m_star[ee]);
        np.history.push_back(pl.history.get(ee));
        np.touching.push_back(pl.touching[ee]);
      }
      np.row_start[k + 1] = static_cast<std::int32_t>(np.partner.size());
    }
    np.cross_slot.assign(np.partner.size(), 0);
    np.build_columns(q.size());
  }
  if (s.wall_contacts.row_start.size() == p.size() + 1)
    out.wall_contacts = select_wall_contacts(s.wall_contacts, keep, std::numeric_limits<std::size_t>::max());

  // clumps whose members are all kept
  const ClumpList& c = s.clumps;
  ClumpList& nc = out.clumps;
  std::vector<std::int32_t> new_clump(c.size(), -1);
  for (size_t k = 0; k < c.size(); ++k) {
    bool all = true, any = false;
    for (auto m = c.member_start[k]; m < c.member_start[k + 1]; ++m) {
      const bool kept = new_index[static_cast<size_t>(c.member[static_cast<size_t>(m)])] >= 0;
      all = all && kept;
      any = any || kept;
    }
    if (any && !all) throw std::invalid_argument("state subset: a rigid clump is cut (keep whole bodies)");
    if (!all) continue;
    new_clump[k] = static_cast<std::int32_t>(nc.size());
    nc.mass.push_back(c.mass[k]);
    nc.principal_inertia.push_back(c.principal_inertia[k]);
    nc.position.push_back(c.position[k]);
    nc.orientation.push_back(c.orientation[k]);
    nc.velocity.push_back(c.velocity[k]);
    nc.angular_momentum.push_back(c.angular_momentum[k]);
    nc.force.push_back(c.force[k]);
    nc.torque.push_back(c.torque[k]);
    nc.rolling_bound.push_back(c.rolling_bound[k]);
    nc.body.push_back(c.body[k]);
    for (auto m = c.member_start[k]; m < c.member_start[k + 1]; ++m) {
      nc.member.push_back(new_index[static_cast<size_t>(c.member[static_cast<size_t>(m)])]);
      nc.member_offset.push_back(c.member_offset[static_cast<size_t>(m)]);
    }
    nc.member_start.push_back(static_cast<std::int32_t>(nc.member.size()));
  }
  for (auto& k : q.clump)
    if (k >= 0) k = new_clump[static_cast<size_t>(k)];
  return out;
}

void keep_first_walls(State& s, std::size_t wall_count) {
  if (s.walls.size() > wall_count) s.walls.resize(wall_count);
  if (s.wall_contacts.row_start.empty()) return;
  std::vector<ParticleIndex> every(s.wall_contacts.row_start.size() - 1);
  std::iota(every.begin(), every.end(), ParticleIndex{0});
  s.wall_contacts = select_wall_contacts(s.wall_contacts, every, wall_count);
}

}  // namespace rollsim::dem
