#include "dem/contact/bonds.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "dem/contact/bond_batch.h"
#include "dem/contact/bond_strength.h"
#include "dem/neighbors/cell_grid.h"
#include "dem/model.h"
#include "dem/parallel.h"
#include "dem/reorder.h"

namespace rollsim::dem {

void BondList::add(ParticleIndex a, ParticleIndex b, double overburden_stress) {
  i.push_back(std::min(a, b));
  j.push_back(std::max(a, b));
  normal_force.push_back(0.0);
  shear_force.push_back(Vec3::Zero());
  twist_moment.push_back(0.0);
  bending_moment.push_back(Vec3::Zero());
  plastic_displacement_m.push_back(0.0);
  overburden_stress_Pa.push_back(overburden_stress);
  force_on_i.push_back(Vec3::Zero());
  torque_on_i.push_back(Vec3::Zero());
  torque_on_j.push_back(Vec3::Zero());
  broken_now.push_back(0);
}

namespace {
// Gives back a vector's spare capacity once it is more than a quarter of its size: bonds are appended one by one
// at formation (the doubling growth leaves up to half of each array unused: 80 MB for the field bed's 321 410
// bonds where 52 MB hold them) and reordered through one scratch buffer that hands its capacity on; removing a few
// broken bonds leaves less than that, so a step where bonds break does not copy every array.
template <class T>
void give_back_slack(std::vector<T>& v) {
  if (v.capacity() > v.size() + v.size() / 4) v.shrink_to_fit();
}
}  // namespace

void BondList::index(size_t n) {
  for_each_array([](auto& v) { give_back_slack(v); });
  row_start.assign(n + 1, 0);
  for (size_t b = 0; b < size(); ++b) {
    ++row_start[static_cast<size_t>(i[b]) + 1];
    ++row_start[static_cast<size_t>(j[b]) + 1];
  }
  std::partial_sum(row_start.begin(), row_start.end(), row_start.begin());
  entry_bond.resize(2 * size());
  entry_sign.resize(2 * size());
  std::vector<std::int32_t> fill(row_start.begin(), row_start.end() - 1);
  for (size_t b = 0; b < size(); ++b) {  // increasing b within every row
    const auto ki = static_cast<size_t>(fill[static_cast<size_t>(i[b])]++);
    entry_bond[ki] = static_cast<std::int32_t>(b);
    entry_sign[ki] = 1;
    const auto kj = static_cast<size_t>(fill[static_cast<size_t>(j[b])]++);
    entry_bond[kj] = static_cast<std::int32_t>(b);
    entry_sign[kj] = -1;
  }
}

void BondList::remap(const std::vector<ParticleIndex>& order, size_t old_count) {
  if (empty()) return;
  std::vector<ParticleIndex> new_index(old_count, -1);
  for (size_t k = 0; k < order.size(); ++k) new_index[static_cast<size_t>(order[k])] = static_cast<ParticleIndex>(k);
  bool dropped = false;
  for (size_t b = 0; b < size(); ++b) {
    ParticleIndex a = new_index[static_cast<size_t>(i[b])], c = new_index[static_cast<size_t>(j[b])];
    if (a < 0 || c < 0) {  // an end was removed (it left the domain): the bond goes with it, not as broken
      broken_now[b] = 1;
      dropped = true;
      continue;
    }
    if (a > c) {
      // i and j swap: the state is "on i" and the axis "from j to i", so the force and moment vectors on the
      // new i are the opposite ones (the scalar normal force and twist, measured along the axis, stay)
      std::swap(a, c);
      shear_force[b] = -shear_force[b];
      bending_moment[b] = -bending_moment[b];
    }
    i[b] = a;
    j[b] = c;
  }
  if (dropped) remove_broken(order.size(), /*reindex=*/false);  // compacts the flagged bonds away
  sort_by_particles(order.size());
  index(order.size());
}

void BondList::sort_by_particles(size_t n) {
  // A counting sort by i, stable, then by j within each i (a handful of bonds each): the bond loop then reads the
  // particles and the per-particle sum the bonds nearly in memory order. Kept in formation order after the
  // particles had been reordered by cell, bond k's ends lay anywhere, and the two loops were bound by cache misses
  // (in a `perf` profile of a settled bed of 321 000 bonds, the per-particle sum's loads were most of its samples).
  const size_t nb = size();
  auto before = [&](size_t x, size_t y) { return i[x] < i[y] || (i[x] == i[y] && j[x] < j[y]); };
  bool sorted = true;  // a reorder that kept the particles' order leaves them sorted: nothing to move
  for (size_t b = 1; b < nb && sorted; ++b) sorted = !before(b, b - 1);
  if (sorted) return;
  std::vector<std::int32_t> start(n + 1, 0);
  for (size_t b = 0; b < nb; ++b) ++start[static_cast<size_t>(i[b]) + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<std::int32_t> perm(nb);  // perm[new] = old
  for (size_t b = 0; b < nb; ++b) perm[static_cast<size_t>(start[static_cast<size_t>(i[b])]++)] = static_cast<std::int32_t>(b);
  for (size_t q = 0, first = 0; q < nb; q = first) {
    const ParticleIndex row = i[static_cast<size_t>(perm[q])];
    while (first < nb && i[static_cast<size_t>(perm[first])] == row) ++first;
    std::sort(perm.begin() + static_cast<std::ptrdiff_t>(q), perm.begin() + static_cast<std::ptrdiff_t>(first),
              [&](std::int32_t x, std::int32_t y) { return j[static_cast<size_t>(x)] < j[static_cast<size_t>(y)]; });
  }
  reorder(perm);
}

void BondList::reorder(const std::vector<std::int32_t>& order) { gather_all_in_order(*this, order); }

void BondList::remove_broken(size_t n, bool reindex) {
  std::vector<std::int32_t> kept;  // in their order
  kept.reserve(size());
  for (size_t b = 0; b < size(); ++b)
    if (!broken_now[b]) kept.push_back(static_cast<std::int32_t>(b));
  reorder(kept);
  if (reindex) index(n);
}

std::int64_t form_bonds(const Model& model, const Particles& p, BondList& bonds) {
  const size_t n = p.size();
  const double f = model.law.bond_contact_radius_factor;
  double r_max = 0.0;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  // members of rigid clumps are never bonded
  auto bondable = [&](size_t k) { return p.body[k] >= 0 && p.clump[k] < 0; };
  for (size_t k = 0; k < n; ++k) {
    if (!bondable(k)) continue;
    r_max = std::max(r_max, p.radius[k]);
    lo = lo.cwiseMin(p.position[k]);
    hi = hi.cwiseMax(p.position[k]);
  }
  std::vector<std::pair<ParticleIndex, ParticleIndex>> found;
  if (r_max > 0.0) {
    const double reach = 2.0 * f * r_max;
    CellGrid grid(lo, hi, reach);
    std::vector<std::int32_t> cell_start(static_cast<size_t>(grid.cell_count()) + 1, 0), sorted;
    for (size_t k = 0; k < n; ++k)
      if (bondable(k)) ++cell_start[static_cast<size_t>(grid.index_of(p.position[k])) + 1];
    std::partial_sum(cell_start.begin(), cell_start.end(), cell_start.begin());
    sorted.resize(static_cast<size_t>(cell_start.back()));
    std::vector<std::int32_t> fill(cell_start.begin(), cell_start.end() - 1);
    for (size_t k = 0; k < n; ++k)
      if (bondable(k)) sorted[static_cast<size_t>(fill[static_cast<size_t>(grid.index_of(p.position[k]))]++)] =
                              static_cast<std::int32_t>(k);
    const auto& dims = grid.dims();
    for (size_t a = 0; a < n; ++a) {
      if (!bondable(a)) continue;
      const auto c = grid.coords(p.position[a]);
      for (int dz = -1; dz <= 1; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            const int x = c[0] + dx, y = c[1] + dy, z = c[2] + dz;
            if (x < 0 || y < 0 || z < 0 || x >= dims[0] || y >= dims[1] || z >= dims[2]) continue;
            const auto cell = static_cast<size_t>(grid.index({x, y, z}));
            for (std::int32_t q = cell_start[cell]; q < cell_start[cell + 1]; ++q) {
              const auto b = static_cast<size_t>(sorted[static_cast<size_t>(q)]);
              if (b <= a || p.body[b] != p.body[a]) continue;
              if (!model.pair(p.material[a], p.material[b]).bond.enabled()) continue;
              const double cut = f * (p.radius[a] + p.radius[b]);
              if ((p.position[a] - p.position[b]).squaredNorm() < cut * cut)
                found.emplace_back(static_cast<ParticleIndex>(a), static_cast<ParticleIndex>(b));
            }
          }
    }
  }
  std::sort(found.begin(), found.end());
  // confinement: depth of each bond centre below the top of the particles, along -g
  const double g = model.gravity.norm();
  const Vec3 up = g > 0.0 ? Vec3(-model.gravity / g) : Vec3::UnitZ();
  double top = -std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < n; ++k) top = std::max(top, p.position[k].dot(up) + p.radius[k]);
  for (const auto& [a, b] : found) {
    const auto ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
    const BondProperties& prop = model.pair(p.material[ia], p.material[ib]).bond;
    double overburden = 0.0;
    if (prop.confinement_strength_ratio > 0.0) {
      const Vec3 centre = p.position[ib] + (p.position[ia] - p.position[ib]) * (p.radius[ib] / (p.radius[ia] + p.radius[ib]));
      overburden = overburden_stress(prop.confinement_bulk_density_kg_m3, g, top - centre.dot(up));
    }
    bonds.add(a, b, overburden);
  }
  bonds.formed = true;
  bonds.index(n);
  return static_cast<std::int64_t>(found.size());
}

BondStress bond_stress(double R, double normal_force, const Vec3& shear_force, double twist_moment,
                       const Vec3& bending_moment) {
  const double A = std::numbers::pi * R * R, J = 0.5 * std::numbers::pi * R * R * R * R;
  return {-normal_force / A + 2.0 * bending_moment.norm() * R / J,
          shear_force.norm() / A + std::abs(twist_moment) * R / J};
}

namespace {

// The pair's mean spin over the step about the bond axis, as its cosine and sine: taken once per bond for both
// carried vectors (the two calls of sin and cos per vector were 14 % of a settled bonded bed's step).
// A bond's spin in one step is small (|w| dt: 7e-5 rad at 1 rad/s and the field bed's step), and there the Taylor
// series to a^6 is exact to rounding (kBondSeriesSpinLimit) at a fraction of the cost of sincos (which was 6 % of a
// settled bonded bed's step), and it is the one the batched lanes take; larger spins take the library's.
struct Spin {
  double angle, cos, sin;
  explicit Spin(double a) : angle(a) {
    if (a == 0.0) {
      cos = 1.0, sin = 0.0;
    } else if (std::abs(a) <= kBondSeriesSpinLimit) {
      cos = series_cos(a), sin = series_sin(a);
    } else {
      cos = std::cos(a), sin = std::sin(a);
    }
  }
};

// A vector of the old bond plane, brought into the current one: projected with its length kept, then turned
// about the axis by the pair's mean spin over the step (so the state turns with a pair that spins as a whole).
inline Vec3 carry_into_plane(const Vec3& v, const Vec3& n, const Spin& spin) {
  const double len2 = v.squaredNorm();
  if (len2 == 0.0) return v;
  Vec3 u = v - n * n.dot(v);
  const double new2 = u.squaredNorm();
  if (new2 == 0.0) return Vec3::Zero();
  if (new2 != len2) u *= std::sqrt(len2 / new2);
  if (spin.angle != 0.0) u = u * spin.cos + n.cross(u) * spin.sin;
  return u;
}

// The strengths (sigma_c, tau_c in Pa) of a bond of these properties formed under overburden_Pa at the strain rates
// |v_n|/L and |v_t|/L (1/s): the pair's (moisture applied), plus confinement, times the rate factor; with neither
// effect exactly the pair's values.
struct Strengths {
  double normal_Pa, shear_Pa;
};
// The strengths without the rate factor: the pair's (moisture applied) plus confinement.
inline Strengths base_strengths(const BondProperties& prop, double overburden_Pa) {
  double sigma_c = prop.normal_strength_Pa, tau_c = prop.shear_strength_Pa;
  if (prop.confinement_strength_ratio > 0.0) {
    sigma_c += prop.confinement_strength_ratio * overburden_Pa;
    tau_c += prop.confinement_strength_ratio * overburden_Pa;
  }
  return {sigma_c, tau_c};
}
inline Strengths bond_strengths(const BondProperties& prop, double overburden_Pa, double normal_rate, double shear_rate) {
  Strengths s = base_strengths(prop, overburden_Pa);
  if (prop.rate_strength_gain_per_decade > 0.0) {
    const double C = prop.rate_strength_gain_per_decade, ref = prop.reference_strain_rate_1_s;
    s.normal_Pa *= rate_strength_factor(C, normal_rate, ref);
    s.shear_Pa *= rate_strength_factor(C, shear_rate, ref);
  }
  return s;
}

// Whether the stresses sigma and tau (Pa) exceed the bond's strengths at these strain rates.
inline bool over_strength(const BondProperties& prop, double overburden_Pa, double sigma, double tau, double normal_rate,
                          double shear_rate) {
  const Strengths s = bond_strengths(prop, overburden_Pa, normal_rate, shear_rate);
  return sigma > s.normal_Pa || tau > s.shear_Pa;
}

// A ductile bond's trial state brought back onto its strengths (bonds.h): the tensile and bending parts of sigma
// scaled by one factor onto sigma_c, the shear and twisting parts of tau by one factor onto tau_c. Returns the
// plastic displacement this takes off, m (a rotation counted at the rim: R_B times the plastic angle).
inline double return_onto_strength(const BondProperties& prop, const Strengths& strength, double& fn, Vec3& ft,
                                   double& mn, Vec3& mt) {
  const double R = prop.radius_m;
  const double A = std::numbers::pi * R * R, J = 0.5 * std::numbers::pi * R * R * R * R;
  const double Sn = prop.normal_stiffness_N_m3, St = prop.shear_stiffness_N_m3;
  double plastic = 0.0;
  // sigma = tension - compression + bending (fn > 0 compressive); compression stays, the rest goes onto sigma_c
  const double tension = std::max(-fn / A, 0.0), compression = std::max(fn / A, 0.0);
  const double bending_moment = mt.norm(), bending = 2.0 * bending_moment * R / J;
  if (tension - compression + bending > strength.normal_Pa) {
    const double keep = (strength.normal_Pa + compression) / (tension + bending);  // in [0, 1)
    if (fn < 0.0) {
      plastic += (1.0 - keep) * -fn / (Sn * A);
      fn *= keep;
    }
    plastic += (1.0 - keep) * bending_moment * R / (Sn * 0.5 * J);
    mt *= keep;
  }
  const double shear_force = ft.norm(), twist = std::abs(mn);
  const double tau = shear_force / A + twist * R / J;
  if (tau > strength.shear_Pa && St > 0.0) {
    const double keep = strength.shear_Pa / tau;
    plastic += (1.0 - keep) * (shear_force / (St * A) + twist * R / (St * J));
    ft *= keep;
    mn *= keep;
  }
  return plastic;
}

// Bond b breaks: marked for removal, its forces zero.
inline void mark_broken(BondList& bl, size_t b) {
  bl.broken_now[b] = 1;
  bl.force_on_i[b].setZero();
  bl.torque_on_i[b].setZero();
  bl.torque_on_j[b].setZero();
}

}  // namespace

bool evaluate_bond(const Model& model, const Particles& p, BondList& bl, size_t b, double dt) {
  const size_t i = static_cast<size_t>(bl.i[b]), j = static_cast<size_t>(bl.j[b]);
  const BondProperties& prop = model.pair(p.material[i], p.material[j]).bond;
  const double R = prop.radius_m;
  const double A = std::numbers::pi * R * R, J = 0.5 * std::numbers::pi * R * R * R * R;
  const Vec3 d = p.position[i] - p.position[j];
  const double dist = d.norm();
  const Vec3 n = d / dist;  // from j to i
  // bond centre: the point dividing the centre line in the ratio of the radii
  const double arm_i = dist * p.radius[i] / (p.radius[i] + p.radius[j]), arm_j = dist - arm_i;
  double fn = bl.normal_force[b], mn = bl.twist_moment[b];
  Vec3 ft = bl.shear_force[b], mt = bl.bending_moment[b];
  if (dt > 0.0) {
    const Vec3& wi = p.angular_velocity[i];
    const Vec3& wj = p.angular_velocity[j];
    const Spin spin(0.5 * (wi + wj).dot(n) * dt);
    ft = carry_into_plane(ft, n, spin);
    mt = carry_into_plane(mt, n, spin);
    const Vec3 v = p.velocity[i] - p.velocity[j] - (arm_i * wi + arm_j * wj).cross(n);
    const double vn = v.dot(n);
    const Vec3 vt = v - vn * n;
    const Vec3 w = wi - wj;
    const double wn = w.dot(n);
    const Vec3 wt = w - wn * n;
    fn -= vn * prop.normal_stiffness_N_m3 * A * dt;
    ft -= vt * (prop.shear_stiffness_N_m3 * A * dt);
    mn -= wn * prop.shear_stiffness_N_m3 * J * dt;
    mt -= wt * (prop.normal_stiffness_N_m3 * 0.5 * J * dt);
    const double sigma = -fn / A + 2.0 * mt.norm() * R / J;
    const double tau = ft.norm() / A + std::abs(mn) * R / J;
    const Strengths strength = bond_strengths(prop, bl.overburden_stress_Pa[b], std::abs(vn) / dist, vt.norm() / dist);
    if (sigma > strength.normal_Pa || tau > strength.shear_Pa) {
      if (!prop.ductile()) {  // brittle: broken at the strength
        mark_broken(bl, b);
        return true;
      }
      const double plastic = bl.plastic_displacement_m[b] + return_onto_strength(prop, strength, fn, ft, mn, mt);
      if (plastic > prop.break_plastic_displacement_m) {  // ductile: broken once its plastic displacement is used up
        mark_broken(bl, b);
        return true;
      }
      bl.plastic_displacement_m[b] = plastic;
    }
    bl.normal_force[b] = fn;
    bl.shear_force[b] = ft;
    bl.twist_moment[b] = mn;
    bl.bending_moment[b] = mt;
  }
  const Vec3 moment = mn * n + mt;  // on i
  const Vec3 nxft = n.cross(ft);
  bl.force_on_i[b] = fn * n + ft;
  bl.torque_on_i[b] = -arm_i * nxft + moment;
  bl.torque_on_j[b] = -arm_j * nxft - moment;
  return false;
}

namespace {

// The particles' and the bonds' Vec3 arrays read as flat arrays of doubles (x, y, z of element k at 3k..3k+2), so that
// the copies in and out of a batch are plain strided loops the compiler can keep in registers and vectorise.
static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 arrays are read as flat arrays of doubles");
inline const double* flat(const std::vector<Vec3>& v) { return v.empty() ? nullptr : v.data()->data(); }
inline double* flat(std::vector<Vec3>& v) { return v.empty() ? nullptr : v.data()->data(); }

// Bonds [first, last) through the batched law (dem/contact/bond_batch.h); returns how many broke.
// The state and the results move between the bond arrays and the batch in loops of their own (contiguous ranges of
// bonds, no branch): a per-bond loop that also copied them, branching on each lane's outcome, was most of the bonds'
// time in a `perf` profile of a bonded clod (its gather 24 % of the step, the lanes 12 %). A lane the scalar law must
// take (a spin past the series' range, a ductile bond yielding) or that breaks is seen to after the copies: its
// state is put back as the step found it before the scalar law restarts from it.
std::int64_t evaluate_bond_batch(const Model& model, const Particles& p, BondList& bl, size_t first, size_t last,
                                 double dt) {
  BondBatch batch;  // 30 kB on the thread's stack
  const int used = static_cast<int>(last - first);
  batch.size = used;
  const ParticleIndex* end_i = bl.i.data() + first;
  const ParticleIndex* end_j = bl.j.data() + first;
  const double* x = flat(p.position);
  const double* v = flat(p.velocity);
  const double* w = flat(p.angular_velocity);
  const double* radius = p.radius.data();
  for (int l = 0; l < used; ++l) {  // the ends' motion, gathered (a bond's ends lie anywhere in its clod)
    const size_t a = static_cast<size_t>(end_i[l]), c = static_cast<size_t>(end_j[l]);
    const size_t i = 3 * a, j = 3 * c;  // their x in the flat arrays
    batch.dx[l] = x[i] - x[j], batch.dy[l] = x[i + 1] - x[j + 1], batch.dz[l] = x[i + 2] - x[j + 2];
    batch.vx[l] = v[i] - v[j], batch.vy[l] = v[i + 1] - v[j + 1], batch.vz[l] = v[i + 2] - v[j + 2];
    batch.wix[l] = w[i], batch.wiy[l] = w[i + 1], batch.wiz[l] = w[i + 2];
    batch.wjx[l] = w[j], batch.wjy[l] = w[j + 1], batch.wjz[l] = w[j + 2];
    batch.radius_i[l] = radius[a], batch.radius_j[l] = radius[c];
  }
  const BondProperties* prop_of[BondBatch::kLanes];  // each lane's pair properties
  // the bonds of a clod are of one material pair: its properties are looked up once per run of equal pairs
  int last_a = -1, last_b = -1;
  const BondProperties* prop = nullptr;
  for (int l = 0; l < used; ++l) {
    const int ma = p.material[static_cast<size_t>(end_i[l])], mb = p.material[static_cast<size_t>(end_j[l])];
    if (ma != last_a || mb != last_b) prop = &model.pair(ma, mb).bond, last_a = ma, last_b = mb;
    prop_of[l] = prop;
    batch.bond_radius[l] = prop->radius_m;
    batch.normal_stiffness[l] = prop->normal_stiffness_N_m3, batch.shear_stiffness[l] = prop->shear_stiffness_N_m3;
    const Strengths strength = base_strengths(*prop, bl.overburden_stress_Pa[first + static_cast<size_t>(l)]);
    batch.normal_strength[l] = strength.normal_Pa, batch.shear_strength[l] = strength.shear_Pa;
  }
  double* fn = bl.normal_force.data() + first;
  double* mn = bl.twist_moment.data() + first;
  double* ft = flat(bl.shear_force) + 3 * first;
  double* mt = flat(bl.bending_moment) + 3 * first;
  for (int l = 0; l < used; ++l) {  // the state as the step starts
    batch.fn[l] = fn[l], batch.mn[l] = mn[l];
    batch.ftx[l] = ft[3 * l], batch.fty[l] = ft[3 * l + 1], batch.ftz[l] = ft[3 * l + 2];
    batch.mtx[l] = mt[3 * l], batch.mty[l] = mt[3 * l + 1], batch.mtz[l] = mt[3 * l + 2];
  }
  const bool advance = dt > 0.0;
  if (advance)
    evaluate_bond_lanes<true>(batch, dt);
  else
    evaluate_bond_lanes<false>(batch, dt);
  if (advance) {
    for (int l = 0; l < used; ++l) {  // the advanced state, every lane's (the exceptions are put right below)
      fn[l] = batch.new_fn[l], mn[l] = batch.new_mn[l];
      ft[3 * l] = batch.new_ftx[l], ft[3 * l + 1] = batch.new_fty[l], ft[3 * l + 2] = batch.new_ftz[l];
      mt[3 * l] = batch.new_mtx[l], mt[3 * l + 1] = batch.new_mty[l], mt[3 * l + 2] = batch.new_mtz[l];
    }
  }
  double* f = flat(bl.force_on_i) + 3 * first;
  double* ti = flat(bl.torque_on_i) + 3 * first;
  double* tj = flat(bl.torque_on_j) + 3 * first;
  for (int l = 0; l < used; ++l) {
    f[3 * l] = batch.fx[l], f[3 * l + 1] = batch.fy[l], f[3 * l + 2] = batch.fz[l];
    ti[3 * l] = batch.tix[l], ti[3 * l + 1] = batch.tiy[l], ti[3 * l + 2] = batch.tiz[l];
    tj[3 * l] = batch.tjx[l], tj[3 * l + 1] = batch.tjy[l], tj[3 * l + 2] = batch.tjz[l];
  }
  if (!advance) return 0;
  std::int64_t broken = 0;
  for (int l = 0; l < used; ++l) {
    if (batch.large_spin[l] == 0.0 && batch.over[l] == 0.0) continue;  // most lanes: done
    const size_t b = first + static_cast<size_t>(l);
    // the scalar law for bond b, from its state as the step found it
    auto scalar = [&] {
      fn[l] = batch.fn[l], mn[l] = batch.mn[l];
      ft[3 * l] = batch.ftx[l], ft[3 * l + 1] = batch.fty[l], ft[3 * l + 2] = batch.ftz[l];
      mt[3 * l] = batch.mtx[l], mt[3 * l + 1] = batch.mty[l], mt[3 * l + 2] = batch.mtz[l];
      broken += evaluate_bond(model, p, bl, b, dt) ? 1 : 0;
    };
    if (batch.large_spin[l] != 0.0) {  // beyond the series' range: the scalar law, with the library's sine
      scalar();
      continue;
    }
    // over the strengths without the rate factor, and (the factor being >= 1) then also over those with it?
    const BondProperties& lane_prop = *prop_of[l];
    if (lane_prop.rate_strength_gain_per_decade <= 0.0 ||
        over_strength(lane_prop, bl.overburden_stress_Pa[b], batch.sigma[l], batch.tau[l], batch.normal_rate[l],
                      batch.shear_rate[l])) {
      if (lane_prop.ductile()) {  // yields: the return onto the strength is the scalar law's (a few bonds a step)
        scalar();
        continue;
      }
      mark_broken(bl, b);
      ++broken;
    }
  }
  return broken;
}

}  // namespace

void add_bond_forces(const Model& model, Particles& p, BondList& bl, bool advance) {
  const std::int64_t nb = static_cast<std::int64_t>(bl.size());
  const double dt = advance ? model.time_step_s : 0.0;
  std::int64_t broken = 0;
  // fixed chunks of the batch's width: a bond is always in the same chunk and lane, whatever the thread count
  constexpr std::int64_t kChunk = BondBatch::kLanes;
  const std::int64_t chunks = (nb + kChunk - 1) / kChunk;
#pragma omp parallel for schedule(static) reduction(+ : broken) if (nb >= kParallelMinItems)
  for (std::int64_t c = 0; c < chunks; ++c) {
    const size_t first = static_cast<size_t>(c * kChunk), last = static_cast<size_t>(std::min(nb, (c + 1) * kChunk));
    broken += evaluate_bond_batch(model, p, bl, first, last, dt);
  }

  // each particle sums its bonds in increasing bond order
  const std::int64_t n = static_cast<std::int64_t>(p.size());
#pragma omp parallel for schedule(static) if (n >= kParallelMinItems)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const size_t i = static_cast<size_t>(ii);
    const std::int32_t begin = bl.row_start[i], end = bl.row_start[i + 1];
    if (begin == end) continue;
    Vec3 f = Vec3::Zero(), t = Vec3::Zero();
    for (std::int32_t e = begin; e < end; ++e) {
      const size_t b = static_cast<size_t>(bl.entry_bond[static_cast<size_t>(e)]);
      if (bl.entry_sign[static_cast<size_t>(e)] > 0) {
        f += bl.force_on_i[b];
        t += bl.torque_on_i[b];
      } else {
        f -= bl.force_on_i[b];
        t += bl.torque_on_j[b];
      }
    }
    p.force[i] += f;
    p.torque[i] += t;
  }
  if (advance) {
    bl.broken_last = broken;
    bl.broken_total += broken;
    if (broken > 0) bl.remove_broken(p.size());
  }
}

std::vector<std::int32_t> bonded_fragments(const Particles& p, const BondList& bl,
                                           std::vector<std::int64_t>& fragment_sizes) {
  const size_t n = p.size();
  // union-find over the bonds
  std::vector<std::int32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&](std::int32_t x) {
    while (parent[static_cast<size_t>(x)] != x) {
      parent[static_cast<size_t>(x)] = parent[static_cast<size_t>(parent[static_cast<size_t>(x)])];
      x = parent[static_cast<size_t>(x)];
    }
    return x;
  };
  for (size_t b = 0; b < bl.size(); ++b) {
    const std::int32_t a = find(bl.i[b]), c = find(bl.j[b]);
    if (a != c) parent[static_cast<size_t>(std::max(a, c))] = std::min(a, c);
  }
  std::vector<std::int64_t> count(n, 0);
  for (size_t k = 0; k < n; ++k)
    if (p.body[k] >= 0) ++count[static_cast<size_t>(find(static_cast<std::int32_t>(k)))];
  // roots ordered by size (largest first), ties by root index: deterministic labels
  std::vector<std::int32_t> roots;
  for (size_t k = 0; k < n; ++k)
    if (count[k] > 0) roots.push_back(static_cast<std::int32_t>(k));
  std::stable_sort(roots.begin(), roots.end(), [&](std::int32_t a, std::int32_t c) {
    return count[static_cast<size_t>(a)] > count[static_cast<size_t>(c)];
  });
  std::vector<std::int32_t> label_of_root(n, -1);
  fragment_sizes.clear();
  for (size_t r = 0; r < roots.size(); ++r) {
    label_of_root[static_cast<size_t>(roots[r])] = static_cast<std::int32_t>(r);
    fragment_sizes.push_back(count[static_cast<size_t>(roots[r])]);
  }
  std::vector<std::int32_t> label(n, -1);
  for (size_t k = 0; k < n; ++k)
    if (p.body[k] >= 0) label[k] = label_of_root[static_cast<size_t>(find(static_cast<std::int32_t>(k)))];
  return label;
}

}  // namespace rollsim::dem
