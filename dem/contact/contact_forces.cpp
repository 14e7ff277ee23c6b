#include "dem/contact/contact_forces.h"
#include "dem/parallel.h"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <limits>
#include <thread>

#include "dem/contact/bonds.h"
#include "dem/contact/contact_response.h"
#include "dem/contact/hertz_mindlin_batch.h"
#include "dem/thread_blocks.h"
#include "dem/integrator.h"

namespace rollsim::dem {

namespace {

// Interaction selection for cohesion (docs/contact-models.md): JKR acts between particles of different
// bodies (clods) or free particles, with the surface energy of their material pair; particles of one clod
// hold together through bonds (and Hertz-Mindlin where they overlap), not through JKR.
inline double contact_surface_energy(const Model& model, const Particles& p, size_t i, size_t j) {
  const std::int32_t bi = p.body[i];
  if (bi >= 0 && bi == p.body[j]) return 0.0;
  return model.pair(p.material[i], p.material[j]).surface_energy_J_m2;
}

// The distance from a contact point to the centre of mass of the body that particle q belongs to: its clump's for a
// clump member (EDEM's rolling arm of a multi-sphere particle), else sphere_arm (the point's distance from q's
// centre), m.
inline double centre_of_mass_distance(const Particles& p, const Vec3* clump_com, size_t q, const Vec3& point,
                                      double sphere_arm) {
  const std::int32_t c = p.clump[q];
  return c >= 0 ? (point - clump_com[static_cast<size_t>(c)]).norm() : sphere_arm;
}

// The mass of the body particle q belongs to: its clump's for a clump member (Particles::inv_mass holds 1 / M_clod),
// else its own, kg.
inline double body_mass(const Particles& p, size_t q) { return p.clump[q] >= 0 ? 1.0 / p.inv_mass[q] : p.mass[q]; }

// The rolling arms, rolling radius and rolling inertia of a contact as the law's rolling convention reads them
// (dem/contact/contact_law.h, docs/contact-models.md). point: the contact point; arm_*: its distance from each sphere's
// centre; j < 0 for a wall.
template <class Law>
inline void set_rolling_geometry(const Model& model, const Particles& p, const Vec3* clump_com, size_t i,
                                 std::int64_t j, const Vec3& point, ContactGeometry& g) {
  if constexpr (Law::rolling == RollingPart::None) {
    g.radius_i = g.radius_j = 0.0;
    g.rolling_inertia = 0.0;
    return;
  }
  const bool wall = j < 0;
  const size_t jj = wall ? i : static_cast<size_t>(j);
  const double ri = p.radius[i], rj = wall ? ri : p.radius[jj];
  const RollingConvention conv = model.law.rolling_convention;
  if constexpr (Law::rolling == RollingPart::ConstantDirectionalTorque) {
    if (conv == RollingConvention::Edem) {
      const bool clod_arm = model.law.rolling_arm == RollingArm::ClodCentreOfMass;
      g.radius_i = clod_arm ? centre_of_mass_distance(p, clump_com, i, point, g.arm_i) : g.arm_i;
      g.radius_j = wall ? g.radius_i : clod_arm ? centre_of_mass_distance(p, clump_com, jj, point, g.arm_j) : g.arm_j;
    } else if (conv == RollingConvention::Liggghts) {
      g.radius_i = g.radius_j = g.R_star;  // a wall: R* = r_i
    } else {
      g.radius_i = ri;
      g.radius_j = rj;
    }
    g.rolling_inertia = 0.0;
  } else {
    // EPSD (Ai et al. 2011): rolling radius R_r = R_i R_j / (R_i + R_j) of the particles' radii, a clod's radius at
    // the contact being its centre of mass's distance from the point (edem); rolling inertia
    // 1 / (1 / (I_i + m_i R_i^2) + 1 / (I_j + m_j R_j^2)) of the bodies (a clod's mass and inertia for a member)
    const bool edem = conv == RollingConvention::Edem && model.law.rolling_arm == RollingArm::ClodCentreOfMass;
    g.radius_i = edem ? centre_of_mass_distance(p, clump_com, i, point, ri) : ri;
    g.radius_j = wall ? g.radius_i : (edem ? centre_of_mass_distance(p, clump_com, jj, point, rj) : rj);
    const double Ii = 1.0 / p.inv_inertia[i] + body_mass(p, i) * g.radius_i * g.radius_i;
    if (wall) {
      g.rolling_inertia = Ii;
    } else {
      const double Ij = 1.0 / p.inv_inertia[jj] + body_mass(p, jj) * g.radius_j * g.radius_j;
      g.rolling_inertia = 1.0 / (1.0 / Ii + 1.0 / Ij);
    }
  }
}

// Whether listed pair kk (i, j), its centres dist2 = |x_i - x_j|^2 apart and its radii summing to radius_sum, is a
// contact: touching, or with JKR apart within the JKR part's reach (parts/jkr_cohesion.h: EDEM's form attracts from
// delta_c on approach, the hysteretic one holds a made contact down to it). Sets gamma, the contact's surface energy
// (JKR only). A pair that stopped being a contact loses its history here. Shared by evaluate_pair and the batch's
// gather, so that both list the same contacts.
template <class Law>
inline bool pair_in_contact(const Model& model, const Particles& p, PairList& pl, size_t i, size_t j, size_t kk,
                            double dist2, double radius_sum, double& gamma) {
  gamma = 0.0;
  if (dist2 < radius_sum * radius_sum) {
    if constexpr (Law::cohesion == CohesionPart::Jkr) gamma = contact_surface_energy(model, p, i, j);
    return true;
  }
  if constexpr (Law::cohesion == CohesionPart::Jkr) {
    if (JkrCohesion::may_hold_apart(model.law.jkr_convention, pl.touching[kk] != 0)) {
      gamma = contact_surface_energy(model, p, i, j);
      if (JkrCohesion::within_reach(model.pair(p.material[i], p.material[j]), gamma, pl.r_star[kk], dist2, radius_sum))
        return true;
    }
  }
  if (pl.touching[kk]) {  // contact broken: its history goes with it
    pl.touching[kk] = 0;
    pl.history.clear_at(kk);
  }
  return false;
}

// One pair of the half list at the current positions: updates its touching flag and history and, when the
// pair is in contact, fills r and returns true.
//
// Never inlined, on purpose: a pair is evaluated in phase 1 when it crosses a block boundary and in phase 2
// otherwise, and which one depends on the split. Inlined into both, the compiler may contract a different set of
// multiply-adds into FMAs in each copy, and the same contact would then give different bits in the two phases,
// that is, depending on the number of threads. One compiled copy gives one result.
template <class Law>
[[gnu::noinline]] bool evaluate_pair(const Model& model, const Particles& p, const Vec3* clump_com, PairList& pl,
                                     size_t i, size_t kk, ContactResult& r) {
  const size_t nm = model.materials.size();
  const size_t j = static_cast<size_t>(pl.partner[kk]);
  const Vec3 d = p.position[i] - p.position[j];
  const double dist2 = d.squaredNorm();
  const double ri = p.radius[i], rj = p.radius[j];
  const double rsum = ri + rj;
  const bool was_touching = pl.touching[kk] != 0;
  const size_t pair_ij = static_cast<size_t>(p.material[i]) * nm + static_cast<size_t>(p.material[j]);
  double gamma;  // JKR: surface energy of this contact
  if (!pair_in_contact<Law>(model, p, pl, i, j, kk, dist2, rsum, gamma)) return false;
  const double dist = std::sqrt(dist2);
  const Vec3 nrm = d * (1.0 / dist);
  const double overlap = rsum - dist;
  ContactGeometry g;
  g.surface_energy_J_m2 = gamma;
  g.normal = nrm;
  g.overlap = overlap;
  g.R_star = pl.r_star[kk];
  g.m_star = pl.m_star[kk];
  g.arm_i = ri - 0.5 * overlap;
  g.arm_j = rj - 0.5 * overlap;
  g.inv_inertia_i = p.inv_inertia[i];
  g.inv_inertia_j = p.inv_inertia[j];
  set_rolling_geometry<Law>(model, p, clump_com, i, static_cast<std::int64_t>(j), p.position[i] - g.arm_i * nrm, g);
  ContactKinematics kin;
  kin.angular_velocity_i = p.angular_velocity[i];
  kin.angular_velocity_j = p.angular_velocity[j];
  // a named vector: the cross product of the sum expression was not inlined (a call per contact)
  const Vec3 surface_spin = g.arm_i * p.angular_velocity[i] + g.arm_j * p.angular_velocity[j];
  kin.relative_velocity = p.velocity[i] - p.velocity[j] - surface_spin.cross(nrm);
  kin.relative_angular_velocity = p.angular_velocity[i] - p.angular_velocity[j];
  ContactHistory h = pl.history.get(kk);
  r = evaluate_contact<Law>(model.law, model.pair_constants[pair_ij], g, kin, h, was_touching, model.time_step_s);
  pl.history.set(kk, h);
  pl.touching[kk] = 1;
  return true;
}

// The force loop is split over threads by blocks of rows (particles in cell order), and each block scatters
// its pairs' forces straight onto both particles, as a serial code does. The sum on particle j is therefore
// always made in one order, whatever the number of threads:
//   m g, then the pairs (i, j) with i < j in increasing i, then j's own row in increasing partner,
// which is exactly the order of a serial scatter over the rows. A pair whose partner lies in a later block
// (a "cross" pair, a few per cent near each block boundary) is evaluated first and kept in the pair list's force
// slots; the block then raises its flag, and a later block, which waits for the flags of all earlier ones (filling
// the wait with its wall contacts), adds it first; the row's block adds it in its place in the row.
// (A per-pair store and a separate gather, as before, cost a third of the step in memory traffic.)
struct RowBlock {
  size_t begin = 0, end = 0;  // rows [begin, end)
};

// A particle's wall contacts, summed, kept until its pairs are in.
struct WallWrench {
  size_t particle;
  Vec3 force, torque;
  double rolling_bound;  // N m, EDEM's rolling resistance of the particle's wall contacts
};

// Waits until an earlier block has raised its flag. The wait is short (a few per cent of a step), so it spins;
// after a while it yields, so that on an oversubscribed machine (parallel sweep jobs, each with its threads) it
// does not burn the time slice of the very thread it waits for.
inline void wait_for(const std::atomic<int>& flag) {
  for (int spins = 0; flag.load(std::memory_order_acquire) == 0; ++spins) {
    if (spins < 4096) {
#if defined(__x86_64__) || defined(__i386__)
      __builtin_ia32_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
}

// Calls visit(i, k) for every cross pair of block b: pair k of row i whose partner lies beyond the block.
template <class Visit>
inline void for_each_cross_pair(const PairList& pl, RowBlock b, Visit&& visit) {
  for (size_t i = b.begin; i < b.end; ++i) {
    const std::int32_t row_end = pl.row_start[i + 1];
    // partners increase within a row: a row whose last partner is inside the block has none
    if (row_end == pl.row_start[i] || static_cast<size_t>(pl.partner[static_cast<size_t>(row_end - 1)]) < b.end)
      continue;
    for (std::int32_t k = pl.row_start[i]; k < row_end; ++k)
      if (static_cast<size_t>(pl.partner[static_cast<size_t>(k)]) >= b.end) visit(i, static_cast<size_t>(k));
  }
}

// Whether this law's contacts sum EDEM's rolling-resistance bounds for the kick (uses_rolling_bounds); false at compile
// time for a law without constant directional torque rolling, so that its loops carry no bound at all.
template <class Law>
inline bool sums_rolling_bounds(const Model& model) {
  return Law::rolling == RollingPart::ConstantDirectionalTorque && uses_rolling_bounds(model.law);
}

// The laws the batch kernel evaluates (dem/contact/hertz_mindlin_batch.h): Hertz-Mindlin with restitution damping and
// constant directional torque rolling or none, without cohesion or with JKR's. Every other mix takes evaluate_pair.
template <class Law>
inline constexpr bool kBatched = Law::normal == NormalPart::Hertz &&
                                 (Law::cohesion == CohesionPart::None || Law::cohesion == CohesionPart::Jkr) &&
                                 Law::damping == DampingPart::HertzRestitution &&
                                 Law::tangential == TangentialPart::MindlinNoSlip &&
                                 (Law::rolling == RollingPart::None ||
                                  Law::rolling == RollingPart::ConstantDirectionalTorque);

// Puts pair kk of row i in the batch if it is a contact (pair_in_contact, as evaluate_pair).
template <class Law>
inline void add_to_batch(const Model& model, const Particles& p, const Vec3* clump_com, PairList& pl, size_t i,
                         size_t kk, HertzMindlinBatch& b) {
  const size_t j = static_cast<size_t>(pl.partner[kk]);
  const Vec3 d = p.position[i] - p.position[j];
  const double ri = p.radius[i], rj = p.radius[j];
  const double rsum = ri + rj;
  const double dist2 = d.squaredNorm();
  double gamma;  // JKR: the contact's surface energy
  if (!pair_in_contact<Law>(model, p, pl, i, j, kk, dist2, rsum, gamma)) return;
  const int l = b.size++;
  if constexpr (Law::cohesion == CohesionPart::Jkr) b.surface_energy[l] = gamma;
  if (b.body_arms) {
    // EDEM's rolling arms of a clod member: the contact point's distance from its clod's centre of mass, the point
    // found as evaluate_pair finds it (set_rolling_geometry), to the bit
    const double dist = std::sqrt(dist2);
    const Vec3 nrm = d * (1.0 / dist);
    const double overlap = rsum - dist;
    const double arm_i = ri - 0.5 * overlap, arm_j = rj - 0.5 * overlap;
    const Vec3 point = p.position[i] - arm_i * nrm;
    b.rolling_arm_i[l] = centre_of_mass_distance(p, clump_com, i, point, arm_i);
    b.rolling_arm_j[l] = centre_of_mass_distance(p, clump_com, j, point, arm_j);
  }
  b.dx[l] = d.x(), b.dy[l] = d.y(), b.dz[l] = d.z();
  b.radius_i[l] = ri, b.radius_j[l] = rj;
  const Vec3 v = p.velocity[i] - p.velocity[j];
  b.vx[l] = v.x(), b.vy[l] = v.y(), b.vz[l] = v.z();
  const Vec3& wi = p.angular_velocity[i];
  const Vec3& wj = p.angular_velocity[j];
  b.wix[l] = wi.x(), b.wiy[l] = wi.y(), b.wiz[l] = wi.z();
  b.wjx[l] = wj.x(), b.wjy[l] = wj.y(), b.wjz[l] = wj.z();
  b.R_star[l] = pl.r_star[kk], b.m_star[l] = pl.m_star[kk];
  b.inv_inertia_i[l] = p.inv_inertia[i], b.inv_inertia_j[l] = p.inv_inertia[j];
  if (b.shared == nullptr) {  // particles of several materials: this pair's constants
    const PairConstants& c = model.pair_constants[static_cast<size_t>(p.material[i]) * model.materials.size() +
                                                  static_cast<size_t>(p.material[j])];
    b.E_star[l] = c.E_star, b.G_star[l] = c.G_star;
    b.damping_factor[l] = c.damping_factor, b.tangential_damping_ratio[l] = c.tangential_damping_ratio;
    b.friction_static[l] = c.friction_static, b.friction_rolling[l] = c.friction_rolling;
  }
  b.was_touching[l] = pl.touching[kk] ? 1.0 : 0.0;
  const Vec3& s = pl.history.tangential(kk);
  b.sx[l] = s.x(), b.sy[l] = s.y(), b.sz[l] = s.z();
  b.pair[l] = static_cast<std::int32_t>(kk);
  b.i[l] = static_cast<std::int32_t>(i);
  b.j[l] = static_cast<std::int32_t>(j);
}

// Evaluates the batch and keeps each lane's history; then hands lane l's force, torque on i and torque on j to
// use(l, f, ti, tj) in lane order, calling before(l) ahead of each lane l and before(b.size) after the last, and
// empties the batch.
template <class Law, class Use, class Before>
inline void flush_batch(const Model& model, PairList& pl, HertzMindlinBatch& b, Use&& use, Before&& before) {
  const bool bounds = sums_rolling_bounds<Law>(model);
  if (b.size == 0) {
    before(0);
    return;
  }
  const RollingConvention conv = model.law.rolling_convention;
  if constexpr (Law::cohesion == CohesionPart::Jkr) {
    if (model.law.jkr_convention == JkrConvention::Edem)
      evaluate_hertz_mindlin_batch<Law::rolling, BatchCohesion::JkrEdem>(b, conv, model.time_step_s);
    else
      evaluate_hertz_mindlin_batch<Law::rolling, BatchCohesion::JkrHysteretic>(b, conv, model.time_step_s);
  } else {
    evaluate_hertz_mindlin_batch<Law::rolling>(b, conv, model.time_step_s);
  }
  for (int l = 0; l < b.size; ++l) {
    const size_t kk = static_cast<size_t>(b.pair[l]);
    pl.touching[kk] = 1;
    pl.history.tangential(kk) = Vec3(b.sx[l], b.sy[l], b.sz[l]);
    before(l);
    use(l, Vec3(b.fx[l], b.fy[l], b.fz[l]), Vec3(b.tix[l], b.tiy[l], b.tiz[l]), Vec3(b.tjx[l], b.tjy[l], b.tjz[l]),
        bounds ? b.bound_i[l] : 0.0, bounds ? b.bound_j[l] : 0.0);
  }
  before(b.size);
  b.size = 0;
}

template <class Law, class Use>
inline void flush_batch(const Model& model, PairList& pl, HertzMindlinBatch& b, Use&& use) {
  flush_batch<Law>(model, pl, b, use, [](int) {});
}

// The cross pairs met in phase 2 between the lanes of a batch: each one's kept result is added to its row's
// particle in its place among the lanes (before lane `before_lane`), so the batch need not be flushed at every
// cross pair. Flushing there left the last block's predecessor with batches of 18 contacts on average instead of
// 64 (the block boundary is a layer of the bed, and its rows hold most of the cross pairs), at twice the cost per
// contact.
struct CrossPairsInBatch {
  static constexpr int kCapacity = HertzMindlinBatch::kLanes;
  int size = 0;
  std::int32_t before_lane[kCapacity], pair[kCapacity], row[kCapacity];
  bool full() const { return size == kCapacity; }
};

// Where block `block` of `blocks` keeps the results of its cross pairs (PairList::cross, cross_slot).
struct CrossStore {
  PairList::CrossResults* own;  // this block's list
  std::int32_t block, blocks;
  void keep(PairList& pl, size_t kk, const Vec3& f, const Vec3& ti, const Vec3& tj, double bi, double bj) const {
    pl.cross_slot[kk] = own->push(f, ti, tj, bi, bj) * blocks + block;
  }
};
// The kept result of cross pair kk (in touch this step), wherever its block kept it: its list and place in it.
struct KeptCrossResult {
  const PairList::CrossResults& list;
  size_t at;
  const Vec3& force_on_i() const { return list.force_on_i[at]; }
  const Vec3& torque_on_i() const { return list.torque_on_i[at]; }
  const Vec3& torque_on_j() const { return list.torque_on_j[at]; }
  double rolling_bound_i() const { return list.rolling_bound_i[at]; }
  double rolling_bound_j() const { return list.rolling_bound_j[at]; }
};
inline KeptCrossResult kept_cross_result(const PairList& pl, size_t kk, std::int32_t blocks) {
  const std::int32_t s = pl.cross_slot[kk];
  return {pl.cross[static_cast<size_t>(s % blocks)], static_cast<size_t>(s / blocks)};
}

// Phase 1: the block's cross pairs, results kept in the block's own list.
template <class Law>
[[gnu::flatten]] void cross_pairs_of_block(const Model& model, const Particles& p, const Vec3* clump_com, PairList& pl,
                                           RowBlock b, HertzMindlinBatch& batch, const CrossStore& store) {
  store.own->clear();
  if constexpr (kBatched<Law>) {
    auto keep = [&](int l, const Vec3& f, const Vec3& ti, const Vec3& tj, double bi, double bj) {
      store.keep(pl, static_cast<size_t>(batch.pair[l]), f, ti, tj, bi, bj);
    };
    for_each_cross_pair(pl, b, [&](size_t i, size_t kk) {
      add_to_batch<Law>(model, p, clump_com, pl, i, kk, batch);
      if (batch.full()) flush_batch<Law>(model, pl, batch, keep);
    });
    flush_batch<Law>(model, pl, batch, keep);
    return;
  }
  for_each_cross_pair(pl, b, [&](size_t i, size_t kk) {
    ContactResult r;
    if (!evaluate_pair<Law>(model, p, clump_com, pl, i, kk, r)) return;
    store.keep(pl, kk, r.force_on_i, r.torque_on_i, r.torque_on_j, r.rolling_bound_i, r.rolling_bound_j);
  });
}

// Phase 2: body force and the earlier blocks' cross pairs on each particle of the block, then the block's
// rows, scattered.
template <class Law>
[[gnu::flatten]] void pairs_of_block(const Model& model, Particles& p, const Vec3* clump_com, PairList& pl, RowBlock b,
                                     HertzMindlinBatch& batch, std::int32_t blocks) {
  // EDEM's rolling resistance: the bounds summed on each particle for the kick (not read or written under the others)
  const bool bounds = sums_rolling_bounds<Law>(model);
  const std::int32_t first_pair = pl.row_start[b.begin];
  for (size_t j = b.begin; j < b.end; ++j) {
    double fx = p.mass[j] * model.gravity.x(), fy = p.mass[j] * model.gravity.y(), fz = p.mass[j] * model.gravity.z();
    double tx = 0, ty = 0, tz = 0;
    double bound = 0.0;  // N m, EDEM's rolling resistance
    for (std::int32_t c = pl.col_start[j]; c < pl.col_start[j + 1]; ++c) {
      const std::int32_t k = pl.col_pair[static_cast<size_t>(c)];
      if (k >= first_pair) break;  // increasing pair index: the rest are this block's
      const size_t kk = static_cast<size_t>(k);
      if (!pl.touching[kk]) continue;
      const KeptCrossResult kept = kept_cross_result(pl, kk, blocks);
      const Vec3& f = kept.force_on_i();
      const Vec3& t = kept.torque_on_j();
      fx -= f.x(), fy -= f.y(), fz -= f.z();
      tx += t.x(), ty += t.y(), tz += t.z();
      if (bounds) bound += kept.rolling_bound_j();
    }
    p.force[j] = Vec3(fx, fy, fz);
    p.torque[j] = Vec3(tx, ty, tz);
    if (bounds) p.rolling_bound[j] = bound;
  }
  if constexpr (kBatched<Law>) {
    auto scatter = [&](int l, const Vec3& f, const Vec3& ti, const Vec3& tj, double bi, double bj) {
      const size_t i = static_cast<size_t>(batch.i[l]), j = static_cast<size_t>(batch.j[l]);
      p.force[i] += f;
      p.torque[i] += ti;
      p.force[j] -= f;
      p.torque[j] += tj;
      if (bounds) p.rolling_bound[i] += bi, p.rolling_bound[j] += bj;
    };
    CrossPairsInBatch cross;
    int next_cross = 0;
    auto kept_before = [&](int l) {  // the cross pairs that come before lane l, with their kept results
      for (; next_cross < cross.size && cross.before_lane[next_cross] <= l; ++next_cross) {
        const size_t i = static_cast<size_t>(cross.row[next_cross]), kk = static_cast<size_t>(cross.pair[next_cross]);
        const KeptCrossResult kept = kept_cross_result(pl, kk, blocks);
        p.force[i] += kept.force_on_i();
        p.torque[i] += kept.torque_on_i();
        if (bounds) p.rolling_bound[i] += kept.rolling_bound_i();
      }
    };
    auto flush = [&] {
      if (cross.size == 0)  // the common case, and the only one on one thread: no check per lane
        flush_batch<Law>(model, pl, batch, scatter);
      else
        flush_batch<Law>(model, pl, batch, scatter, kept_before);
      cross.size = 0;
      next_cross = 0;
    };
    for (size_t i = b.begin; i < b.end; ++i) {
      const std::int32_t row_end = pl.row_start[i + 1];
      for (std::int32_t k = pl.row_start[i]; k < row_end; ++k) {
        const size_t kk = static_cast<size_t>(k);
        if (static_cast<size_t>(pl.partner[kk]) >= b.end) {  // a cross pair, evaluated in phase 1: in its place
          if (!pl.touching[kk]) continue;
          const int c = cross.size++;
          cross.before_lane[c] = batch.size, cross.pair[c] = static_cast<std::int32_t>(kk);
          cross.row[c] = static_cast<std::int32_t>(i);
          if (cross.full()) flush();
          continue;
        }
        add_to_batch<Law>(model, p, clump_com, pl, i, kk, batch);
        if (batch.full()) flush();
      }
    }
    flush();
    return;
  }
  for (size_t i = b.begin; i < b.end; ++i) {
    // plain scalars: the compiler keeps them in registers (Eigen temporaries here stayed on the stack)
    double fx = p.force[i].x(), fy = p.force[i].y(), fz = p.force[i].z();
    double tx = p.torque[i].x(), ty = p.torque[i].y(), tz = p.torque[i].z();
    double bound = bounds ? p.rolling_bound[i] : 0.0;
    const std::int32_t row_end = pl.row_start[i + 1];
    for (std::int32_t k = pl.row_start[i]; k < row_end; ++k) {
      const size_t kk = static_cast<size_t>(k);
      const size_t j = static_cast<size_t>(pl.partner[kk]);
      if (j >= b.end) {  // a cross pair, evaluated in phase 1
        if (!pl.touching[kk]) continue;
        const KeptCrossResult kept = kept_cross_result(pl, kk, blocks);
        const Vec3& f = kept.force_on_i();
        const Vec3& t = kept.torque_on_i();
        fx += f.x(), fy += f.y(), fz += f.z();
        tx += t.x(), ty += t.y(), tz += t.z();
        if (bounds) bound += kept.rolling_bound_i();
        continue;
      }
      ContactResult r;
      if (!evaluate_pair<Law>(model, p, clump_com, pl, i, kk, r)) continue;
      fx += r.force_on_i.x(), fy += r.force_on_i.y(), fz += r.force_on_i.z();
      tx += r.torque_on_i.x(), ty += r.torque_on_i.y(), tz += r.torque_on_i.z();
      p.force[j] -= r.force_on_i;
      p.torque[j] += r.torque_on_j;
      if (bounds) bound += r.rolling_bound_i, p.rolling_bound[j] += r.rolling_bound_j;
    }
    p.force[i] = Vec3(fx, fy, fz);
    p.torque[i] = Vec3(tx, ty, tz);
    if (bounds) p.rolling_bound[i] = bound;
  }
}

// Stage 2 helper: the contacts of particle i with the walls near it.
template <class Law>
void wall_contacts_of(const Model& model, State& s, size_t i, std::vector<geometry::SurfacePoint>& points,
                      std::vector<std::uint8_t>& touched_now, Vec3& force, Vec3& torque, double& rolling_bound) {
  Particles& p = s.particles;
  WallContactList& wc = s.wall_contacts;
  const std::int32_t begin = wc.row_start[i], end = wc.row_start[i + 1];
  const double ri = p.radius[i];
  touched_now.assign(static_cast<size_t>(end - begin), 0);  // entries of this row touched in this step
  for (std::int32_t k = begin; k < end;) {
    const std::int32_t w = wc.wall[static_cast<size_t>(k)];
    std::int32_t k_end = k;
    while (k_end < end && wc.wall[static_cast<size_t>(k_end)] == w) ++k_end;
    const Wall& wall = model.walls[static_cast<size_t>(w)];
    const WallState& ws = s.walls[static_cast<size_t>(w)];
    const PairConstants& c = model.pair(p.material[i], wall.material);
    double reach = ri;                          // m, from the centre: contacts to collect
    [[maybe_unused]] double gamma = 0.0;        // JKR: surface energy of the particle-wall pair
    [[maybe_unused]] double break_overlap = 0;  // JKR: delta_c, a made contact holds down to it
    if constexpr (Law::cohesion == CohesionPart::Jkr) {
      gamma = c.surface_energy_J_m2;
      break_overlap = JkrCohesion::wall_break_overlap(c, ri, gamma);
      reach = ri - break_overlap;
    }
    points.clear();
    geometry::collect_surface_points(wall.shape, ws.to_local(p.position[i]), reach, points, /*deduplicate=*/true);
    for (const auto& sp : points) {
      const double overlap = ri - sp.distance;
      if constexpr (Law::cohesion != CohesionPart::Jkr) {
        if (!(overlap > 0.0)) continue;
      }
      // this feature's history slot; a contact the skin guarantee missed gets a fresh record
      ContactHistory scratch;
      ContactHistory* h = &scratch;
      bool was_touching = false;
      size_t slot = std::numeric_limits<size_t>::max();
      for (std::int32_t q = k; q < k_end; ++q)
        if (wc.feature[static_cast<size_t>(q)] == sp.feature) {
          slot = static_cast<size_t>(q);
          h = &wc.history[slot];
          was_touching = wc.touching[slot] != 0;
          break;
        }
      if constexpr (Law::cohesion == CohesionPart::Jkr) {
        if (!JkrCohesion::wall_contact_exists(model.law.jkr_convention, gamma, overlap, break_overlap, was_touching))
          continue;
      }
      const Vec3 nrm = ws.to_world_direction(sp.normal);
      const Vec3 point = ws.to_world_point(sp.point);
      ContactGeometry g;
      g.normal = nrm;
      g.overlap = overlap;
      g.R_star = ri;
      // a clod member's contact moves the whole clod: its effective mass is the clod's (Particles::inv_mass holds
      // 1 / M_clod for members), as EDEM takes the multi-sphere particle's mass; the member's own share would damp
      // a 90 mm clod's impact with 0.05 of the damping its restitution asks for
      g.m_star = body_mass(p, i);
      g.arm_i = ri - overlap;  // the contact point is on the wall surface
      g.arm_j = 0.0;
      g.inv_inertia_i = p.inv_inertia[i];
      g.inv_inertia_j = 0.0;
      g.j_is_wall = true;  // the wall takes the reaction couple of i's rolling resistance
      set_rolling_geometry<Law>(model, p, s.clumps.position.data(), i, -1, point, g);
      g.surface_energy_J_m2 = gamma;
      ContactKinematics kin;
      kin.angular_velocity_i = p.angular_velocity[i];
      kin.angular_velocity_j = ws.angular_velocity;
      kin.relative_velocity = p.velocity[i] - g.arm_i * p.angular_velocity[i].cross(nrm) - ws.point_velocity(point);
      kin.relative_angular_velocity = p.angular_velocity[i] - ws.angular_velocity;
      const ContactResult r = evaluate_contact<Law>(model.law, c, g, kin, *h, was_touching, model.time_step_s);
      force += r.force_on_i;
      torque += r.torque_on_i;
      rolling_bound += r.rolling_bound_i;
      if (slot != std::numeric_limits<size_t>::max()) {
        touched_now[slot - static_cast<size_t>(begin)] = 1;
        wc.force_on_wall[slot] += -r.force_on_i;
        wc.couple_on_wall[slot] += r.torque_on_j;
        wc.contact_point[slot] = point;
      }
    }
    k = k_end;
  }
  for (std::int32_t k = begin; k < end; ++k) {
    const size_t kk = static_cast<size_t>(k);
    const std::uint8_t now = touched_now[static_cast<size_t>(k - begin)];
    if (!now && wc.touching[kk]) wc.history[kk] = ContactHistory{};
    wc.touching[kk] = now;
  }
}

template <class Law>
void compute_forces_with(const Model& model, State& s, double kick_dt) {
  Particles& p = s.particles;
  PairList& pl = s.pairs;
  WallContactList& wc = s.wall_contacts;
  const std::int64_t n = static_cast<std::int64_t>(p.size());
  std::fill(wc.force_on_wall.begin(), wc.force_on_wall.end(), Vec3::Zero());
  std::fill(wc.couple_on_wall.begin(), wc.couple_on_wall.end(), Vec3::Zero());
  const bool bounds = sums_rolling_bounds<Law>(model);
  const double half = 0.5 * kick_dt;
  const int team = n >= kParallelMinItems ? omp_get_max_threads() : 1;
  ThreadBlocks& blocks = s.force_loop_blocks;
  blocks.prepare(team);
  // one material for every particle (a soil bed): the batches take its constants once (dem/contact/hertz_mindlin_batch.h)
  const PairConstants* shared_constants = nullptr;
  if constexpr (kBatched<Law>) {
    const std::int32_t first = n > 0 ? p.material[0] : 0;
    bool one_material = true;
    for (const std::int32_t m : p.material) one_material &= m == first;  // no early exit: it vectorises
    if (n > 0 && one_material) shared_constants = &model.pair(first, first);
  }
  // the batch kernel serves spheres and clod members alike; with EDEM's rolling convention a clod member's rolling
  // arm is its clod's (set_rolling_geometry), which the gather then computes per pair (body_arms)
  const bool body_arms = Law::rolling == RollingPart::ConstantDirectionalTorque && !s.clumps.empty() &&
                         model.law.rolling_convention == RollingConvention::Edem &&
                         model.law.rolling_arm == RollingArm::ClodCentreOfMass;
  const Vec3* clump_com = s.clumps.position.data();
  // cross_done[t]: thread t's cross pairs are evaluated (a block needs the earlier blocks' before its rows)
  std::vector<std::atomic<int>> cross_done(static_cast<size_t>(team));
  if (pl.cross.size() < static_cast<size_t>(team)) pl.cross.resize(static_cast<size_t>(team));
#pragma omp parallel num_threads(team)
  {
    const double t_start = omp_get_wtime();
    const int t = omp_get_thread_num();
    const int team_now = omp_get_num_threads();
    const bool tuned = team_now == team;
    ThreadBlocks equal;  // a smaller team than asked for (rare): equal pair counts
    if (!tuned) equal.prepare(team_now);
    const auto [row_begin, row_end] = (tuned ? blocks : equal).rows(pl.row_start, static_cast<size_t>(n), t);
    const RowBlock block{row_begin, row_end};
    HertzMindlinBatch batch;  // 22 kB on the thread's stack
    batch.shared = shared_constants;
    batch.body_arms = body_arms;
    const CrossStore store{&pl.cross[static_cast<size_t>(t)], t, team_now};
    cross_pairs_of_block<Law>(model, p, clump_com, pl, block, batch, store);
    if (tuned) cross_done[static_cast<size_t>(t)].store(1, std::memory_order_release);
    // the block's wall contacts while the earlier blocks finish their cross pairs; kept, and added after the
    // pairs (the fixed order: pairs, then walls)
    std::vector<geometry::SurfacePoint> points;
    std::vector<std::uint8_t> touched_now;
    std::vector<WallWrench> walls;
    for (size_t i = block.begin; i < block.end; ++i) {
      if (wc.row_start[i] == wc.row_start[i + 1]) continue;
      WallWrench w{i, Vec3::Zero(), Vec3::Zero(), 0.0};
      wall_contacts_of<Law>(model, s, i, points, touched_now, w.force, w.torque, w.rolling_bound);
      walls.push_back(w);
    }
    double waited = 0.0;
    if (tuned) {
      const double w0 = omp_get_wtime();
      for (int q = 0; q < t; ++q) wait_for(cross_done[static_cast<size_t>(q)]);
      waited = omp_get_wtime() - w0;
    } else {
#pragma omp barrier
    }
    pairs_of_block<Law>(model, p, clump_com, pl, block, batch, team_now);
    // the block's particles are complete (only earlier rows reach them): walls, then the closing half kick
    for (const WallWrench& w : walls) {
      p.force[w.particle] += w.force;
      p.torque[w.particle] += w.torque;
      if (bounds) p.rolling_bound[w.particle] += w.rolling_bound;
    }
    if (kick_dt > 0.0)
      for (size_t i = block.begin; i < block.end; ++i) kick_particle(p, i, half, bounds);
    if (tuned) blocks.record(t, omp_get_wtime() - t_start - waited);
  }
  blocks.rebalance();

  // Stage 3: wall wrenches, summed serially in entry order (deterministic).
  for (auto& ws : s.walls) {
    ws.force.setZero();
    ws.torque.setZero();
  }
  for (size_t k = 0; k < wc.size(); ++k) {
    if (!wc.touching[k]) continue;
    WallState& ws = s.walls[static_cast<size_t>(wc.wall[k])];
    ws.force += wc.force_on_wall[k];
    ws.torque += (wc.contact_point[k] - ws.torque_reference).cross(wc.force_on_wall[k]) + wc.couple_on_wall[k];
  }
}

}  // namespace

double contact_range_extra_m(const Model& model, const Particles& particles) {
  if (model.law.cohesion != CohesionPart::Jkr) return 0.0;
  double r_max = 0.0;
  for (double r : particles.radius) r_max = std::max(r_max, r);
  double extra = 0.0;
  for (const auto& c : model.pair_constants) extra = std::max(extra, JkrCohesion::range_extra_m(c, r_max));
  return extra;
}

void compute_forces(const Model& model, State& s, double kick_dt, double* bond_seconds) {
  if (s.bonds.empty()) {
    if (kick_dt > 0.0) s.bonds.broken_last = 0;
    dispatch_contact_law(model.law, [&](auto law) { compute_forces_with<decltype(law)>(model, s, kick_dt); });
    return;
  }
  // with bonds the closing half kick waits for the bond forces (one more sweep over the particles)
  dispatch_contact_law(model.law, [&](auto law) { compute_forces_with<decltype(law)>(model, s, 0.0); });
  const double t0 = bond_seconds ? omp_get_wtime() : 0.0;
  add_bond_forces(model, s.particles, s.bonds, /*advance=*/kick_dt > 0.0);
  if (kick_dt > 0.0) half_kick(s.particles, kick_dt, uses_rolling_bounds(model.law));
  if (bond_seconds) *bond_seconds += omp_get_wtime() - t0;
}

}  // namespace rollsim::dem
