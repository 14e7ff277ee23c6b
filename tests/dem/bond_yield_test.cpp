// The yielding bond (dem/contact/bonds.h, "yield") against its closed form: an elastic-perfectly-plastic spring
// that breaks at a plastic displacement. Pulled apart at a constant speed, a bond of stiffness S_n, strength sigma_c
// and break displacement d_p holds S_n A u until u = sigma_c / S_n, then sigma_c A until u = sigma_c / S_n + d_p, and
// breaks there; the plastic work is sigma_c A d_p. Unloaded from the plateau it springs back along S_n A and carries
// no force at u = the plastic stretch it took. Twisted, the same holds for the twisting moment with tau_c J / R_B and
// the plastic slip R_B theta_p at the disc's rim. With d_p = 0 the bond is EDEM's brittle one and breaks at the
// elastic limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include "test_models.h"

using namespace rollsim::dem;
using std::numbers::pi;

namespace {

constexpr double kRadius = 0.005;                                 // m
constexpr double kSn = 1e9, kBondRadius = 0.004;                  // N/m^3, m
constexpr double kSigmaC = 2e5, kTauC = 3e5;                      // Pa: yields at 0.2 mm stretch, 0.3 mm rim slip
constexpr double kBreak = 3e-4;                                   // m, plastic displacement at break
const double kArea = pi * kBondRadius * kBondRadius;              // m^2
const double kPolar = 0.5 * pi * kBondRadius * kBondRadius * kBondRadius * kBondRadius;  // J, m^4

BondProperties yielding_bond(double break_plastic_displacement_m) {
  BondProperties b = fixtures::bond(kSn, kSn, kSigmaC, kTauC, kBondRadius);
  b.break_plastic_displacement_m = break_plastic_displacement_m;
  return b;
}

// One sample of the bond's load path: the displacement imposed (stretch u in m, or twist angle in rad), the load it
// holds (N, or N m) and its plastic displacement (m).
struct Sample {
  double imposed, load, plastic_m;
};

// Two touching soil spheres of one clod, bonded at the first step and both kinematic (no mass: they keep the
// velocities given). `drive(step, particles)` sets sphere 1's velocity or spin before each step; `load(particles,
// bonds)` reads what is measured. Returns the samples up to the break (the last is the last step the bond held).
std::vector<Sample> drive_bond(const BondProperties& bond, double dt, int steps,
                               const std::function<void(int, Particles&, size_t)>& drive,
                               const std::function<Sample(const Particles&, const BondList&, size_t, size_t)>& measure) {
  ContactLaw law = fixtures::law(DampingPart::None, TangentialPart::None, RollingPart::None);
  law.bond = BondPart::ParallelBond;
  PairProperties props{0.5, 0.5, 0.0, 0.0, bond};
  Model m = fixtures::two_material_model(props, law);
  m.time_step_s = dt;
  m.domain_lo = Vec3(-1, -1, -1);
  m.domain_hi = Vec3(1, 1, 1);
  State s;
  s.particles.add(0, Vec3(0, 0, 0), kRadius, 2680.0, 0, /*body=*/0);
  s.particles.add(1, Vec3(2 * kRadius, 0, 0), kRadius, 2680.0, 0, /*body=*/0);
  for (size_t k = 0; k < 2; ++k) {
    s.particles.inv_mass[k] = 0.0;
    s.particles.inv_inertia[k] = 0.0;
  }
  Simulation sim(std::move(m), std::move(s));
  std::vector<Sample> path;
  for (int k = 0; k < steps; ++k) {
    Particles& p = sim.state().particles;
    const size_t i1 = p.id[0] == 1 ? 0 : 1;
    drive(k, p, i1);
    sim.step();
    if (sim.state().bonds.broken_total > 0) return path;
    const Particles& q = sim.state().particles;
    const size_t j1 = q.id[0] == 1 ? 0 : 1;
    path.push_back(measure(q, sim.state().bonds, j1, 1 - j1));
  }
  ADD_FAILURE() << "the bond did not break in " << steps << " steps";
  return path;
}

// the stretch and tension of the pulled pair
Sample tension(const Particles& p, const BondList& b, size_t i1, size_t i0) {
  return {(p.position[i1] - p.position[i0]).norm() - 2 * kRadius, -p.force[i1].x(),
          b.empty() ? 0.0 : b.plastic_displacement_m[0]};
}

double max_load(const std::vector<Sample>& path) {
  double f = 0.0;
  for (const auto& s : path) f = std::max(f, s.load);
  return f;
}

// plastic work of the path: the integral of load d(imposed) minus the elastic energy left, J (displacements in m)
double plastic_work(const std::vector<Sample>& path, double stiffness) {
  double w = 0.0;
  for (size_t k = 1; k < path.size(); ++k)
    w += 0.5 * (path[k].load + path[k - 1].load) * (path[k].imposed - path[k - 1].imposed);
  const double f = path.back().load;
  return w - f * f / (2.0 * stiffness);
}

}  // namespace

TEST(BondYield, PulledApartItHoldsSigmaCAUntilThePlasticDisplacementAndBreaksThere) {
  const double v = 1e-3, dt = 1e-5;  // 10 nm a step: 20 000 steps to the elastic limit
  const auto path = drive_bond(
      yielding_bond(kBreak), dt, 2000000, [&](int, Particles& p, size_t i1) { p.velocity[i1] = Vec3(v, 0, 0); },
      tension);
  ASSERT_FALSE(path.empty());
  const double plateau = kSigmaC * kArea, u_yield = kSigmaC / kSn, u_break = u_yield + kBreak;
  // elastic up to the limit: S_n A u
  for (const auto& s : path)
    if (s.imposed < 0.9 * u_yield) {
      ASSERT_NEAR(s.load, kSn * kArea * s.imposed, 1e-6 * plateau) << s.imposed;
    }
  // the plateau: never above sigma_c A, and at it once past the limit
  EXPECT_NEAR(max_load(path) / plateau, 1.0, 1e-9);
  for (const auto& s : path)
    if (s.imposed > 1.01 * u_yield) {
      ASSERT_NEAR(s.load / plateau, 1.0, 1e-9) << s.imposed;
    }
  // breaks at the elastic limit plus the plastic displacement (to a step's travel)
  EXPECT_NEAR(path.back().imposed, u_break, 2 * v * dt);
  EXPECT_NEAR(path.back().plastic_m, kBreak, 2 * v * dt);
  // the work it took is sigma_c A d_p (the trapezoid rule's error is a step's share)
  const double w = plastic_work(path, kSn * kArea);
  EXPECT_NEAR(w / (plateau * kBreak), 1.0, 1e-3);
  std::printf("tension: plateau %.6f N (sigma_c A %.6f), broke at stretch %.5f mm (predicted %.5f), plastic work "
              "%.4e J (sigma_c A d_p %.4e)\n",
              max_load(path), plateau, path.back().imposed * 1e3, u_break * 1e3, w, plateau * kBreak);
}

TEST(BondYield, UnloadedFromThePlateauItSpringsBackAndKeepsItsPlasticStretch) {
  const double v = 1e-3, dt = 1e-5;
  const double u_turn = kSigmaC / kSn + 0.5 * kBreak;  // half way along the plateau
  const int turn = static_cast<int>(std::lround(u_turn / (v * dt)));
  // out to u_turn, back towards the start, out again: it must break only once the plastic displacement is used up
  std::vector<Sample> path = drive_bond(
      yielding_bond(kBreak), dt, 6000000,
      [&](int k, Particles& p, size_t i1) {
        const double sign = k < turn ? 1.0 : (k < 2 * turn ? -1.0 : 1.0);
        p.velocity[i1] = Vec3(sign * v, 0, 0);
      },
      tension);
  ASSERT_GT(path.size(), static_cast<size_t>(2 * turn));
  const double stiffness = kSn * kArea, plastic = 0.5 * kBreak;
  // on the way back the load falls along the elastic slope and is zero at the plastic stretch
  const Sample& back = path[static_cast<size_t>(turn + turn / 4)];
  EXPECT_NEAR(back.load, kSigmaC * kArea - stiffness * (u_turn - back.imposed), 1e-6 * kSigmaC * kArea);
  double u_zero = 0.0;
  for (size_t k = static_cast<size_t>(turn); k < static_cast<size_t>(2 * turn); ++k)
    if (path[k].load <= 0.0 && path[k - 1].load > 0.0) u_zero = path[k].imposed;
  EXPECT_NEAR(u_zero, plastic, 2 * v * dt);
  EXPECT_NEAR(path[static_cast<size_t>(2 * turn - 1)].plastic_m, plastic, 2 * v * dt);  // compression is not capped
  // reloaded, it yields again at sigma_c A, at a stretch the plastic one larger, and breaks at the same total plastic
  // displacement: the elastic limit plus d_p beyond the first plastic stretch
  EXPECT_NEAR(max_load(path) / (kSigmaC * kArea), 1.0, 1e-9);
  EXPECT_NEAR(path.back().plastic_m, kBreak, 2 * v * dt);
  EXPECT_NEAR(path.back().imposed, kSigmaC / kSn + kBreak, 2 * v * dt);
  std::printf("unloaded at %.4f mm: zero load at %.5f mm (plastic %.5f), broke at %.5f mm (predicted %.5f)\n",
              u_turn * 1e3, u_zero * 1e3, plastic * 1e3, path.back().imposed * 1e3, (kSigmaC / kSn + kBreak) * 1e3);
}

TEST(BondYield, TwistedItHoldsTauCJOverRUntilThePlasticSlipAtTheRimAndBreaksThere) {
  const double w = 0.1, dt = 1e-5;  // rad/s about the bond's axis: 4 nm of rim slip a step
  auto twist = [&](const Particles& p, const BondList& b, size_t i1, size_t) {
    return Sample{0.0, std::abs(p.torque[i1].x()), b.empty() ? 0.0 : b.plastic_displacement_m[0]};
  };
  double angle = 0.0;
  std::vector<Sample> path = drive_bond(
      yielding_bond(kBreak), dt, 20000000,
      [&](int, Particles& p, size_t i1) { p.angular_velocity[i1] = Vec3(w, 0, 0); },
      [&](const Particles& p, const BondList& b, size_t i1, size_t i0) {
        angle += w * dt;
        Sample s = twist(p, b, i1, i0);
        s.imposed = angle;
        return s;
      });
  ASSERT_FALSE(path.empty());
  const double plateau = kTauC * kPolar / kBondRadius;              // N m
  const double angle_yield = kTauC / (kSn * kBondRadius);           // rad: M = S_t J theta
  const double angle_break = angle_yield + kBreak / kBondRadius;     // rad
  EXPECT_NEAR(max_load(path) / plateau, 1.0, 1e-9);
  for (const auto& s : path)
    if (s.imposed < 0.9 * angle_yield) {
      ASSERT_NEAR(s.load, kSn * kPolar * s.imposed, 1e-6 * plateau) << s.imposed;
    }
  EXPECT_NEAR(path.back().imposed, angle_break, 2 * w * dt);
  EXPECT_NEAR(path.back().plastic_m, kBreak, 2 * w * dt * kBondRadius);
  std::printf("twist: plateau %.6e N m (tau_c J / R_B %.6e), broke at %.5f rad (predicted %.5f)\n", max_load(path),
              plateau, path.back().imposed, angle_break);
}

TEST(BondYield, WithoutAPlasticDisplacementItIsTheBrittleBondAndBreaksAtTheElasticLimit) {
  const double v = 1e-3, dt = 1e-5;
  const auto path = drive_bond(
      yielding_bond(0.0), dt, 2000000, [&](int, Particles& p, size_t i1) { p.velocity[i1] = Vec3(v, 0, 0); },
      tension);
  ASSERT_FALSE(path.empty());
  EXPECT_NEAR(path.back().imposed, kSigmaC / kSn, 2 * v * dt);
  EXPECT_LE(max_load(path), kSigmaC * kArea);
  EXPECT_EQ(path.back().plastic_m, 0.0);
}
