#pragma once
// The Hertz-Mindlin law (Hertz normal, restitution damping, Mindlin no-slip spring with the Coulomb limit, and
// constant directional torque rolling in each of its conventions, or none), with or without EDEM's JKR cohesion,
// evaluated for a batch of particle-particle contacts at once, in structure-of-arrays form, so that the compiler
// runs the lanes in SIMD registers (AVX-512: 8 contacts per instruction). It is the same law, formula for formula,
// as evaluate_contact in dem/contact/contact_response.h, which stays the reference (and serves walls, EEPA and EPSD
// rolling); tests/dem/hertz_mindlin_batch_test.cpp holds the two together to round-off.
//
// With JKR each lane carries its contact's surface energy: a lane of gamma > 0 takes the JKR force at the contact
// radius of dem/contact/jkr.h (its closed-form quartic, branch-free, vectorises like the rest) and may be apart
// (negative overlap, down to delta_c: the caller lists it by JkrCohesion's rules); a lane of gamma = 0 (two spheres
// of one clod, a pair without adhesion) takes Hertz's. The JKR part's friction offset follows its convention.
//
// Every contact goes through the same lane code whichever lane it lands in and however full the batch is (the
// batch is padded to whole vectors), so a contact's result does not depend on its neighbours in the batch. The
// force loop relies on that for results independent of the number of threads.
//
// The pair constants (E*, G*, damping, friction) come per lane, or, when every particle is of one material (a
// soil bed, the benchmark deck), once for the batch (`shared`): then the lanes' constant arrays are neither filled
// nor read, which saves 12 of the gather's memory operations per contact (+4.8 % on the benchmark, 1 thread). Which of
// the two a step uses depends on the particles' materials only, never on the thread count.
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "dem/contact/contact_law.h"
#include "dem/contact/jkr.h"

namespace rollsim::dem {

// The cohesion the lanes evaluate: none (Hertz), or JKR with its friction offset in EDEM's form (the repulsive part
// of the force) or the hysteretic one (2 F_pull-off); dem/contact/parts/jkr_cohesion.h. A template parameter, not a
// flag read in the loop: a select between the two forms inside the lane loop kept GCC 12 from vectorising it.
enum class BatchCohesion { None, JkrEdem, JkrHysteretic };

struct HertzMindlinBatch {
  static constexpr int kLanes = 64;  // contacts per batch (a multiple of every SIMD width)
  int size = 0;
  // inputs, per contact; j's quantities for a pair, i relative to j
  alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes];  // m, x_i - x_j
  alignas(64) double radius_i[kLanes], radius_j[kLanes];  // m
  alignas(64) double vx[kLanes], vy[kLanes], vz[kLanes];  // m/s, v_i - v_j
  alignas(64) double wix[kLanes], wiy[kLanes], wiz[kLanes], wjx[kLanes], wjy[kLanes], wjz[kLanes];  // rad/s
  alignas(64) double R_star[kLanes], m_star[kLanes];                                               // m, kg
  alignas(64) double inv_inertia_i[kLanes], inv_inertia_j[kLanes];                                 // 1/(kg m^2)
  alignas(64) double E_star[kLanes], G_star[kLanes];                                               // Pa
  alignas(64) double damping_factor[kLanes], tangential_damping_ratio[kLanes];
  alignas(64) double friction_static[kLanes], friction_rolling[kLanes];
  alignas(64) double was_touching[kLanes];  // 1: the history below is the contact's, 0: a new contact
  alignas(64) double surface_energy[kLanes];  // J/m^2, JKR's gamma (read only by the JKR lanes; 0: Hertz)
  // EDEM's rolling arms, the contact point's distance from each body's centre of mass (a rigid clod's for a member),
  // m; read only when body_arms is set (a state with clumps), else the lanes take the spheres' own arms
  alignas(64) double rolling_arm_i[kLanes], rolling_arm_j[kLanes];
  // the Mindlin spring stretch, m: read, then overwritten with the new one
  alignas(64) double sx[kLanes], sy[kLanes], sz[kLanes];
  // outputs: force on i (j receives the opposite), torques about i's and j's centres
  alignas(64) double fx[kLanes], fy[kLanes], fz[kLanes];
  alignas(64) double tix[kLanes], tiy[kLanes], tiz[kLanes], tjx[kLanes], tjy[kLanes], tjz[kLanes];
  // EDEM's rolling resistance mu_r F_n R on i and on j, N m (ContactResult::rolling_bound_i/_j); 0 under the others
  alignas(64) double bound_i[kLanes], bound_j[kLanes];
  // when set, the constants of every lane, and E_star to friction_rolling above are not used
  const PairConstants* shared = nullptr;
  bool body_arms = false;  // EDEM's rolling convention with rigid clumps: rolling_arm_i / _j filled
  // bookkeeping of the caller: which pair each lane is
  std::int32_t pair[kLanes];
  std::int32_t i[kLanes], j[kLanes];

  bool full() const { return size == kLanes; }
};

// The lane loop for per-lane constants (kShared false) or the batch's shared ones (kShared true), with JKR or Hertz
// alone (Cohesion).
// Never inlined: one compiled copy serves the cross pairs and the rest alike, so that a contact gets the same bits
// in both (inlined copies may contract multiply-adds into FMAs differently; see evaluate_pair).
template <RollingPart Rolling, RollingConvention Conv, bool kShared, BatchCohesion Cohesion, bool kBodyArms = false>
[[gnu::noinline]] void evaluate_hertz_mindlin_lanes(HertzMindlinBatch& b, double dt) {
  constexpr bool kJkr = Cohesion != BatchCohesion::None;
  static_assert(Rolling == RollingPart::None || Rolling == RollingPart::ConstantDirectionalTorque);
  constexpr int kPad = 16;
  const int used = b.size;
  if (used == 0) return;
  const int n = (used + kPad - 1) / kPad * kPad;
  for (int l = used; l < n; ++l) {  // padding: a harmless copy of a real contact
    b.dx[l] = b.dx[0], b.dy[l] = b.dy[0], b.dz[l] = b.dz[0];
    b.radius_i[l] = b.radius_i[0], b.radius_j[l] = b.radius_j[0];
    b.vx[l] = b.vx[0], b.vy[l] = b.vy[0], b.vz[l] = b.vz[0];
    b.wix[l] = b.wix[0], b.wiy[l] = b.wiy[0], b.wiz[l] = b.wiz[0];
    b.wjx[l] = b.wjx[0], b.wjy[l] = b.wjy[0], b.wjz[l] = b.wjz[0];
    b.R_star[l] = b.R_star[0], b.m_star[l] = b.m_star[0];
    b.inv_inertia_i[l] = b.inv_inertia_i[0], b.inv_inertia_j[l] = b.inv_inertia_j[0];
    if constexpr (!kShared) {
      b.E_star[l] = b.E_star[0], b.G_star[l] = b.G_star[0];
      b.damping_factor[l] = b.damping_factor[0], b.tangential_damping_ratio[l] = b.tangential_damping_ratio[0];
      b.friction_static[l] = b.friction_static[0], b.friction_rolling[l] = b.friction_rolling[0];
    }
    b.was_touching[l] = b.was_touching[0];
    if constexpr (kJkr) b.surface_energy[l] = b.surface_energy[0];
    if constexpr (kBodyArms) b.rolling_arm_i[l] = b.rolling_arm_i[0], b.rolling_arm_j[l] = b.rolling_arm_j[0];
    b.sx[l] = b.sx[0], b.sy[l] = b.sy[0], b.sz[l] = b.sz[0];
  }
  // the shared constants in locals: read once, not once per lane through a pointer the stores might alias
  const PairConstants* sc = b.shared;
  const double E_shared = kShared ? sc->E_star : 0.0, G_shared = kShared ? sc->G_star : 0.0;
  const double damping_shared = kShared ? sc->damping_factor : 0.0;
  const double tdr_shared = kShared ? sc->tangential_damping_ratio : 0.0;
  const double mu_shared = kShared ? sc->friction_static : 0.0, mu_r_shared = kShared ? sc->friction_rolling : 0.0;
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double E_star = kShared ? E_shared : b.E_star[l], G_star = kShared ? G_shared : b.G_star[l];
    const double damping_factor = kShared ? damping_shared : b.damping_factor[l];
    const double tangential_damping_ratio = kShared ? tdr_shared : b.tangential_damping_ratio[l];
    const double friction_static = kShared ? mu_shared : b.friction_static[l];
    const double friction_rolling = kShared ? mu_r_shared : b.friction_rolling[l];
    // geometry: unit normal from j to i, overlap, lever arms to the contact point
    const double dist = std::sqrt(b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l]);
    const double inv_dist = 1.0 / dist;
    const double nx = b.dx[l] * inv_dist, ny = b.dy[l] * inv_dist, nz = b.dz[l] * inv_dist;
    const double overlap = b.radius_i[l] + b.radius_j[l] - dist;
    const double arm_i = b.radius_i[l] - 0.5 * overlap, arm_j = b.radius_j[l] - 0.5 * overlap;
    // relative velocity of i's contact point: v_i - v_j - (arm_i w_i + arm_j w_j) x n
    const double ux = arm_i * b.wix[l] + arm_j * b.wjx[l];
    const double uy = arm_i * b.wiy[l] + arm_j * b.wjy[l];
    const double uz = arm_i * b.wiz[l] + arm_j * b.wjz[l];
    const double vx = b.vx[l] - (uy * nz - uz * ny);
    const double vy = b.vy[l] - (uz * nx - ux * nz);
    const double vz = b.vz[l] - (ux * ny - uy * nx);

    // normal: Hertz F = 4/3 E* a delta with a = sqrt(R* delta); damping c_n = -2 sqrt(5/6) beta sqrt(2 E* a m*)
    double a, fn_elastic;
    [[maybe_unused]] double friction_offset = 0.0;  // JKR: added to F_n in the Coulomb and rolling limits
    if constexpr (kJkr) {
      // both forces computed, one selected: a gamma = 0 lane is Hertz's (touching), the others JKR's (any overlap
      // down to delta_c); each formula is fed values it is defined for, so no lane makes a NaN
      const double gamma = b.surface_energy[l];
      const bool adhesive = gamma > 0.0;
      const double gamma_jkr = adhesive ? gamma : 1.0;
      const double R_star = b.R_star[l];
      const double a_jkr = kernels::jkr_contact_radius(E_star, R_star, gamma_jkr, overlap);
      const double f_jkr = kernels::jkr_force(E_star, R_star, gamma_jkr, a_jkr);
      const double overlap_hertz = overlap > 0.0 ? overlap : 0.0;
      const double a_hertz = std::sqrt(R_star * overlap_hertz);
      a = adhesive ? a_jkr : a_hertz;
      fn_elastic = adhesive ? f_jkr : 4.0 / 3.0 * E_star * a_hertz * overlap_hertz;
      // EDEM: the repulsive part 4 E* a^3 / (3 R*); hysteretic: 2 F_pull-off (parts/jkr_cohesion.h)
      const double offset = Cohesion == BatchCohesion::JkrEdem
                                ? kernels::jkr_repulsive_force(E_star, R_star, a_jkr) - f_jkr
                                : 2.0 * kernels::jkr_pull_off_force(R_star, gamma_jkr);
      friction_offset = adhesive ? offset : 0.0;
    } else {
      a = std::sqrt(b.R_star[l] * overlap);
      fn_elastic = 4.0 / 3.0 * E_star * a * overlap;
    }
    const double vn = vx * nx + vy * ny + vz * nz;
    const double damping_n = damping_factor * std::sqrt(2.0 * E_star * a * b.m_star[l]);
    const double fn = fn_elastic - damping_n * vn;

    // tangential: the spring turned into the current tangent plane with its length kept, stretched by v_t dt
    const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;
    const bool was = b.was_touching[l] != 0.0;
    double sx = was ? b.sx[l] : 0.0, sy = was ? b.sy[l] : 0.0, sz = was ? b.sz[l] : 0.0;
    const double len2 = sx * sx + sy * sy + sz * sz;
    const double ns = nx * sx + ny * sy + nz * sz;
    sx -= nx * ns, sy -= ny * ns, sz -= nz * ns;
    const double new2 = sx * sx + sy * sy + sz * sz;
    const double keep = new2 > 0.0 && new2 != len2 ? std::sqrt(len2 / (new2 > 0.0 ? new2 : 1.0)) : 1.0;
    sx = sx * keep + vtx * dt, sy = sy * keep + vty * dt, sz = sz * keep + vtz * dt;
    const double St = 8.0 * G_star * a;
    double ftx = -St * sx, fty = -St * sy, ftz = -St * sz;
    const double limit = friction_static * std::abs(kJkr ? fn + friction_offset : fn);
    const double ft2 = ftx * ftx + fty * fty + ftz * ftz;
    if (ft2 > limit * limit) {
      // sliding: the spring sits at the Coulomb limit, no damping
      const double scale = limit / std::sqrt(ft2);
      ftx *= scale, fty *= scale, ftz *= scale;
      const double inv_St = 1.0 / St;
      sx = -ftx * inv_St, sy = -fty * inv_St, sz = -ftz * inv_St;
    } else {
      const double ct = damping_n * tangential_damping_ratio;
      ftx -= ct * vtx, fty -= ct * vty, ftz -= ct * vtz;
    }
    b.sx[l] = sx, b.sy[l] = sy, b.sz[l] = sz;
    b.fx[l] = fn * nx + ftx, b.fy[l] = fn * ny + fty, b.fz[l] = fn * nz + ftz;
    // contact point at -arm_i n from i and +arm_j n from j: torques -arm n x f_t
    const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;
    double tix = -arm_i * cx, tiy = -arm_i * cy, tiz = -arm_i * cz;
    double tjx = -arm_j * cx, tjy = -arm_j * cy, tjz = -arm_j * cz;

    double bound_i = 0.0, bound_j = 0.0;
    if constexpr (Rolling == RollingPart::ConstantDirectionalTorque && Conv == RollingConvention::Edem) {
      // EDEM: mu_r F_n^el R on each sphere against its own rotation, R the contact point's distance from its centre:
      // the bound the kick applies (dem/rolling_brake.h)
      // no rolling resistance without a positive normal force (JKR may pull): the force taken as 0 there
      const double fn_with_offset = fn_elastic + friction_offset;
      const double fn_rolling = kJkr ? (fn_with_offset > 0.0 ? fn_with_offset : 0.0) : fn_elastic;
      const double mu_r = friction_rolling;  // >= 0 (the scene reader's range)
      const double rolling_arm_i = kBodyArms ? b.rolling_arm_i[l] : arm_i;
      const double rolling_arm_j = kBodyArms ? b.rolling_arm_j[l] : arm_j;
      bound_i = mu_r * fn_rolling * rolling_arm_i;
      bound_j = mu_r * fn_rolling * rolling_arm_j;
    } else if constexpr (Rolling == RollingPart::ConstantDirectionalTorque) {
      // a torque mu_r F_n^el r against the relative rotation (LIGGGHTS: twisting removed, arm R* on both), capped
      // at what stops it within the step
      double wrx = b.wix[l] - b.wjx[l], wry = b.wiy[l] - b.wjy[l], wrz = b.wiz[l] - b.wjz[l];
      if constexpr (Conv == RollingConvention::Liggghts) {
        const double wn = wrx * nx + wry * ny + wrz * nz;
        wrx -= wn * nx, wry -= wn * ny, wrz -= wn * nz;
      }
      const double w2 = wrx * wrx + wry * wry + wrz * wrz;
      const double mu_r = friction_rolling;
      if (mu_r > 0.0 && w2 > 0.0) {
        const double wmag = std::sqrt(w2 > 0.0 ? w2 : 1.0);
        const double arm_ri = Conv == RollingConvention::Liggghts ? b.R_star[l] : b.radius_i[l];
        const double arm_rj = Conv == RollingConvention::Liggghts ? b.R_star[l] : b.radius_j[l];
        const double fn_rolling = kJkr ? fn_elastic + friction_offset : fn_elastic;
        double Ti = mu_r * fn_rolling * arm_ri;
        double Tj = mu_r * fn_rolling * arm_rj;
        const double stop_rate = (Ti * b.inv_inertia_i[l] + Tj * b.inv_inertia_j[l]) * dt;
        if (stop_rate > wmag) {
          const double cap = wmag / stop_rate;
          Ti *= cap, Tj *= cap;
        }
        const double inv_w = 1.0 / wmag;
        const double ex = wrx * inv_w, ey = wry * inv_w, ez = wrz * inv_w;
        tix -= Ti * ex, tiy -= Ti * ey, tiz -= Ti * ez;
        tjx += Tj * ex, tjy += Tj * ey, tjz += Tj * ez;
      }
    }
    b.tix[l] = tix, b.tiy[l] = tiy, b.tiz[l] = tiz;
    b.tjx[l] = tjx, b.tjy[l] = tjy, b.tjz[l] = tjz;
    if constexpr (Rolling == RollingPart::ConstantDirectionalTorque && Conv == RollingConvention::Edem)
      b.bound_i[l] = bound_i, b.bound_j[l] = bound_j;  // read only under EDEM's form (uses_rolling_bounds)
  }
}

// Evaluates lanes [0, b.size) (padded to whole vectors with copies of lane 0's inputs, whose results are not
// used). Without JKR the contacts must be touching (|d| < r_i + r_j); with it (kJkr) a lane of surface energy > 0
// may be apart down to delta_c. dt: s.
template <RollingPart Rolling, BatchCohesion Cohesion = BatchCohesion::None>
inline void evaluate_hertz_mindlin_batch(HertzMindlinBatch& b, RollingConvention conv, double dt) {
  // arms: the clods' rolling arms from the caller (EDEM's convention with rigid clumps only)
  auto with = [&](auto c, auto arms) {
    constexpr RollingConvention C = decltype(c)::value;
    constexpr bool kBodyArms = decltype(arms)::value;
    if (b.shared != nullptr)
      evaluate_hertz_mindlin_lanes<Rolling, C, true, Cohesion, kBodyArms>(b, dt);
    else
      evaluate_hertz_mindlin_lanes<Rolling, C, false, Cohesion, kBodyArms>(b, dt);
  };
  if constexpr (Rolling == RollingPart::None) {
    with(std::integral_constant<RollingConvention, RollingConvention::Relative>{}, std::false_type{});  // no rolling
  } else {
    switch (conv) {
      case RollingConvention::Edem: {
        constexpr std::integral_constant<RollingConvention, RollingConvention::Edem> edem{};
        if (b.body_arms)  // rigid clods: the arms to the bodies' centres of mass
          with(edem, std::true_type{});
        else
          with(edem, std::false_type{});
        break;
      }
      case RollingConvention::Liggghts:
        with(std::integral_constant<RollingConvention, RollingConvention::Liggghts>{}, std::false_type{});
        break;
      case RollingConvention::Relative:
      default: with(std::integral_constant<RollingConvention, RollingConvention::Relative>{}, std::false_type{}); break;
    }
  }
}

}  // namespace rollsim::dem
