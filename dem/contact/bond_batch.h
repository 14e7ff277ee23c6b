#pragma once
// The parallel-bond law of dem/contact/bonds.h evaluated for a batch of bonds at once, in structure-of-arrays form,
// so that the compiler runs the lanes in SIMD registers (as dem/contact/hertz_mindlin_batch.h does for contacts).
// It is the same law, formula for formula, as the scalar evaluation in dem/contact/bonds.cpp, which stays the
// reference; tests/dem/bond_batch_test.cpp holds the two together to round-off.
//
// The break test is split: the lanes compare the stresses with the strengths the caller gathered without the rate
// factor (the pair's, plus confinement) and flag a bond over them in `over`; only a flagged bond can be over its
// strength with the rate factor too (the factor is >= 1), so the caller takes that factor (a log10 per bond) for the
// flagged bonds alone, in bond order. A bond whose spin over the step exceeds 0.01 rad, which the lanes turn by the
// Taylor series only valid below it, is flagged in large_spin, and the caller evaluates it with the scalar law instead.
//
// A bond's result does not depend on its lane or on the batch (the batch is padded to whole vectors with copies of
// lane 0), so it does not depend on how the bonds are split over threads.
#include <cmath>
#include <cstdint>
#include <numbers>

namespace rollsim::dem {

struct BondBatch {
  static constexpr int kLanes = 64;  // bonds per batch (a multiple of every SIMD width)
  int size = 0;
  // inputs, per bond; i relative to j
  alignas(64) double dx[kLanes], dy[kLanes], dz[kLanes];  // m, x_i - x_j
  alignas(64) double radius_i[kLanes], radius_j[kLanes];  // m, the spheres'
  alignas(64) double vx[kLanes], vy[kLanes], vz[kLanes];  // m/s, v_i - v_j
  alignas(64) double wix[kLanes], wiy[kLanes], wiz[kLanes], wjx[kLanes], wjy[kLanes], wjz[kLanes];  // rad/s
  alignas(64) double bond_radius[kLanes];                                                         // R_B, m
  alignas(64) double normal_stiffness[kLanes], shear_stiffness[kLanes];                           // S_n, S_t, N/m^3
  // sigma_c and tau_c without the rate factor (the pair's plus confinement), Pa
  alignas(64) double normal_strength[kLanes], shear_strength[kLanes];
  // the bond's state on i as the step starts (N, N m), kept: a bond the caller hands to the scalar law restarts from it
  alignas(64) double fn[kLanes], ftx[kLanes], fty[kLanes], ftz[kLanes];
  alignas(64) double mn[kLanes], mtx[kLanes], mty[kLanes], mtz[kLanes];
  // the state advanced by the step (written only with an advance)
  alignas(64) double new_fn[kLanes], new_ftx[kLanes], new_fty[kLanes], new_ftz[kLanes];
  alignas(64) double new_mn[kLanes], new_mtx[kLanes], new_mty[kLanes], new_mtz[kLanes];
  // outputs: force on i (j receives the opposite), torques about i's and j's centres
  alignas(64) double fx[kLanes], fy[kLanes], fz[kLanes];
  alignas(64) double tix[kLanes], tiy[kLanes], tiz[kLanes], tjx[kLanes], tjy[kLanes], tjz[kLanes];
  // for the break test: sigma = -F_n/A + 2|M_t|R_B/J, tau = |F_t|/A + |M_n|R_B/J (Pa), the strain rates |v_n|/L and
  // |v_t|/L (1/s); 1 where the spin exceeded the series' range (the lane's results are not to be used)
  alignas(64) double sigma[kLanes], tau[kLanes], normal_rate[kLanes], shear_rate[kLanes];
  alignas(64) double large_spin[kLanes];
  alignas(64) double over[kLanes];  // 1 where sigma > normal_strength or tau > shear_strength (after an advance)
  // (lane l is bond first + l of the caller's range: dem/contact/bonds.cpp)

  bool full() const { return size == kLanes; }
};

// The spin angle below which the series below for its cosine and sine are exact to rounding (the first term left
// out, a^8 / 8!, is below 1e-20 for |a| <= 0.01), rad.
inline constexpr double kBondSeriesSpinLimit = 0.01;

// cos a and sin a by their Taylor series to a^6 and a^7, for |a| <= kBondSeriesSpinLimit: the lanes' and, below that
// limit, the scalar law's (dem/contact/bonds.cpp)
[[gnu::always_inline]] inline double series_cos(double a) {
  const double a2 = a * a;
  return 1.0 - a2 * (1.0 / 2.0 - a2 * (1.0 / 24.0 - a2 * (1.0 / 720.0)));
}
[[gnu::always_inline]] inline double series_sin(double a) {
  const double a2 = a * a;
  return a * (1.0 - a2 * (1.0 / 6.0 - a2 * (1.0 / 120.0 - a2 * (1.0 / 5040.0))));
}

// Evaluates lanes [0, b.size). With `advance` the bonds integrate one step of dt (s) into new_*; without, the forces
// of the current state are computed and new_* are not written.
template <bool kAdvance>
[[gnu::noinline]] void evaluate_bond_lanes(BondBatch& b, double dt) {
  constexpr int kPad = 16;
  const int used = b.size;
  if (used == 0) return;
  const int n = (used + kPad - 1) / kPad * kPad;
  for (int l = used; l < n; ++l) {  // padding: a harmless copy of a real bond
    b.dx[l] = b.dx[0], b.dy[l] = b.dy[0], b.dz[l] = b.dz[0];
    b.radius_i[l] = b.radius_i[0], b.radius_j[l] = b.radius_j[0];
    b.vx[l] = b.vx[0], b.vy[l] = b.vy[0], b.vz[l] = b.vz[0];
    b.wix[l] = b.wix[0], b.wiy[l] = b.wiy[0], b.wiz[l] = b.wiz[0];
    b.wjx[l] = b.wjx[0], b.wjy[l] = b.wjy[0], b.wjz[l] = b.wjz[0];
    b.bond_radius[l] = b.bond_radius[0];
    b.normal_stiffness[l] = b.normal_stiffness[0], b.shear_stiffness[l] = b.shear_stiffness[0];
    b.normal_strength[l] = b.normal_strength[0], b.shear_strength[l] = b.shear_strength[0];
    b.fn[l] = b.fn[0], b.ftx[l] = b.ftx[0], b.fty[l] = b.fty[0], b.ftz[l] = b.ftz[0];
    b.mn[l] = b.mn[0], b.mtx[l] = b.mtx[0], b.mty[l] = b.mty[0], b.mtz[l] = b.mtz[0];
  }
#pragma omp simd
  for (int l = 0; l < n; ++l) {
    const double R = b.bond_radius[l];
    const double A = std::numbers::pi * R * R, J = 0.5 * std::numbers::pi * R * R * R * R;
    const double dist = std::sqrt(b.dx[l] * b.dx[l] + b.dy[l] * b.dy[l] + b.dz[l] * b.dz[l]);
    const double nx = b.dx[l] / dist, ny = b.dy[l] / dist, nz = b.dz[l] / dist;  // from j to i
    // bond centre: the point dividing the centre line in the ratio of the radii
    const double arm_i = dist * b.radius_i[l] / (b.radius_i[l] + b.radius_j[l]), arm_j = dist - arm_i;
    double fn = b.fn[l], mn = b.mn[l];
    double ftx = b.ftx[l], fty = b.fty[l], ftz = b.ftz[l];
    double mtx = b.mtx[l], mty = b.mty[l], mtz = b.mtz[l];
    if constexpr (kAdvance) {
      const double wix = b.wix[l], wiy = b.wiy[l], wiz = b.wiz[l];
      const double wjx = b.wjx[l], wjy = b.wjy[l], wjz = b.wjz[l];
      // the pair's mean spin about the axis over the step turns the carried vectors with it
      const double angle = 0.5 * ((wix + wjx) * nx + (wiy + wjy) * ny + (wiz + wjz) * nz) * dt;
      b.large_spin[l] = std::abs(angle) > kBondSeriesSpinLimit ? 1.0 : 0.0;
      const double c = series_cos(angle), s = series_sin(angle);
      const bool turns = angle != 0.0;
      // a vector of the old bond plane brought into the current one: projected with its length kept, then turned
      auto carry = [&](double& ux, double& uy, double& uz) {
        const double len2 = ux * ux + uy * uy + uz * uz;
        const double along = nx * ux + ny * uy + nz * uz;
        double px = ux - nx * along, py = uy - ny * along, pz = uz - nz * along;
        const double new2 = px * px + py * py + pz * pz;
        const double keep = new2 > 0.0 && new2 != len2 ? std::sqrt(len2 / (new2 > 0.0 ? new2 : 1.0)) : 1.0;
        px *= keep, py *= keep, pz *= keep;
        const double rx = px * c + (ny * pz - nz * py) * s;
        const double ry = py * c + (nz * px - nx * pz) * s;
        const double rz = pz * c + (nx * py - ny * px) * s;
        const bool zero = len2 == 0.0 || new2 == 0.0;
        ux = zero ? 0.0 : (turns ? rx : px);
        uy = zero ? 0.0 : (turns ? ry : py);
        uz = zero ? 0.0 : (turns ? rz : pz);
      };
      carry(ftx, fty, ftz);
      carry(mtx, mty, mtz);
      // relative velocity at the bond centre: v_i - v_j - (arm_i w_i + arm_j w_j) x n
      const double ux = arm_i * wix + arm_j * wjx, uy = arm_i * wiy + arm_j * wjy, uz = arm_i * wiz + arm_j * wjz;
      const double vx = b.vx[l] - (uy * nz - uz * ny);
      const double vy = b.vy[l] - (uz * nx - ux * nz);
      const double vz = b.vz[l] - (ux * ny - uy * nx);
      const double vn = vx * nx + vy * ny + vz * nz;
      const double vtx = vx - vn * nx, vty = vy - vn * ny, vtz = vz - vn * nz;
      const double wx = wix - wjx, wy = wiy - wjy, wz = wiz - wjz;
      const double wn = wx * nx + wy * ny + wz * nz;
      const double wtx = wx - wn * nx, wty = wy - wn * ny, wtz = wz - wn * nz;
      const double Sn = b.normal_stiffness[l], St = b.shear_stiffness[l];
      fn -= vn * Sn * A * dt;
      const double kt = St * A * dt;
      ftx -= vtx * kt, fty -= vty * kt, ftz -= vtz * kt;
      mn -= wn * St * J * dt;
      const double kb = Sn * 0.5 * J * dt;
      mtx -= wtx * kb, mty -= wty * kb, mtz -= wtz * kb;
      const double sigma = -fn / A + 2.0 * std::sqrt(mtx * mtx + mty * mty + mtz * mtz) * R / J;
      const double tau = std::sqrt(ftx * ftx + fty * fty + ftz * ftz) / A + std::abs(mn) * R / J;
      b.sigma[l] = sigma, b.tau[l] = tau;
      b.over[l] = sigma > b.normal_strength[l] || tau > b.shear_strength[l] ? 1.0 : 0.0;
      b.normal_rate[l] = std::abs(vn) / dist;
      b.shear_rate[l] = std::sqrt(vtx * vtx + vty * vty + vtz * vtz) / dist;
      b.new_fn[l] = fn, b.new_mn[l] = mn;
      b.new_ftx[l] = ftx, b.new_fty[l] = fty, b.new_ftz[l] = ftz;
      b.new_mtx[l] = mtx, b.new_mty[l] = mty, b.new_mtz[l] = mtz;
    }
    // on i: the force fn n + F_t, the moment M_n n + M_t, and the shear force's couple about each centre
    const double cx = ny * ftz - nz * fty, cy = nz * ftx - nx * ftz, cz = nx * fty - ny * ftx;  // n x F_t
    const double Mx = mn * nx + mtx, My = mn * ny + mty, Mz = mn * nz + mtz;
    b.fx[l] = fn * nx + ftx, b.fy[l] = fn * ny + fty, b.fz[l] = fn * nz + ftz;
    b.tix[l] = -arm_i * cx + Mx, b.tiy[l] = -arm_i * cy + My, b.tiz[l] = -arm_i * cz + Mz;
    b.tjx[l] = -arm_j * cx - Mx, b.tjy[l] = -arm_j * cy - My, b.tjz[l] = -arm_j * cz - Mz;
  }
}

}  // namespace rollsim::dem
