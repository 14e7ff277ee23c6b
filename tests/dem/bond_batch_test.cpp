// The batched parallel-bond law (dem/contact/bond_batch.h, through add_bond_forces) against the scalar law
// (evaluate_bond) on random bonds in every regime: loaded and unstressed, slow and fast spins (beyond the series'
// range the batch hands the bond to the scalar law), bonds that break in tension or in shear, with the confinement
// and rate effects on, ductile bonds that yield or break at their plastic displacement; and the forces of the
// current state without a step.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>
#include <random>

#include "dem/contact/bond_batch.h"
#include "dem/contact/bonds.h"
#include "test_models.h"

using namespace rollsim::dem;

namespace {

constexpr double kBondRadius = 0.0035;  // m

constexpr double kBreakPlastic = 1e-3;  // m, of the ductile bonds (the third beyond their strength overshoots by up to 0.6 mm)

BondProperties random_bond_properties(bool effects, bool ductile) {
  BondProperties b = fixtures::bond(1.65e8, 1.2e8, 6.0e4, 8.0e4, kBondRadius);
  if (ductile) b.break_plastic_displacement_m = kBreakPlastic;
  if (effects) {
    b.confinement_strength_ratio = 0.3;
    b.confinement_bulk_density_kg_m3 = 1300.0;
    b.rate_strength_gain_per_decade = 0.1;
    b.reference_strain_rate_1_s = 1e-3;
  }
  return b;
}

struct Bed {
  Model model;
  State state;
};

// 300 spheres in bonded pairs (one bond each, so every bond's ends are its own), at random poses, velocities and
// spins, each bond with a random carried state: a third unstressed, a third well inside its strength, a third near
// or beyond it (ductile ones with a plastic displacement up to 1.2 times the break's).
Bed random_bonds(unsigned seed, bool effects, bool ductile) {
  PairProperties props{0.5, 0.5, 0.0, 0.0, random_bond_properties(effects, ductile)};
  ContactLaw law = fixtures::law(DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip, RollingPart::None);
  law.bond = BondPart::ParallelBond;
  Bed bed{fixtures::two_material_model(props, law), State{}};
  bed.model.time_step_s = 7.3e-5;
  bed.model.finalize();  // the pair constants the bond loop reads
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0), pos(0.0, 1.0);
  auto vec = [&](double scale) -> Vec3 { return Vec3(u(rng), u(rng), u(rng)) * scale; };
  Particles& p = bed.state.particles;
  const int pairs = 150;
  for (int k = 0; k < pairs; ++k) {
    const double ri = 0.004 + 0.002 * pos(rng), rj = 0.004 + 0.002 * pos(rng);
    const Vec3 centre(0.03 * k, 0.0, 0.1);
    const Vec3 axis = vec(1.0).normalized();
    p.add(2 * k, centre, ri, 2680.0, 0, /*body=*/k);
    p.add(2 * k + 1, centre - axis * (0.98 * (ri + rj)), rj, 2680.0, 0, /*body=*/k);
    for (int e = 0; e < 2; ++e) {
      const size_t q = p.size() - 1 - static_cast<size_t>(e);
      p.velocity[q] = vec(k % 5 == 0 ? 0.5 : 0.01);
      // spins: none, slow (the series), and fast about the bond's axis, so that the step's angle passes 0.01 rad
      // (the scalar law)
      p.angular_velocity[q] = k % 7 == 0   ? Vec3(Vec3::Zero())
                              : k % 4 == 0 ? Vec3(axis * (200.0 + 300.0 * pos(rng)) + vec(50.0))
                                           : vec(2.0);
    }
    BondList& bl = bed.state.bonds;
    bl.add(2 * k, 2 * k + 1, /*overburden=*/effects ? 2000.0 * pos(rng) : 0.0);
    const size_t b = bl.size() - 1;
    const double level = k % 3 == 0 ? 0.0 : k % 3 == 1 ? 0.05 : 2.5;  // of a force that reaches the strength
    const double A = std::numbers::pi * kBondRadius * kBondRadius;
    bl.normal_force[b] = level * 6.0e4 * A * u(rng);
    bl.shear_force[b] = vec(level * 8.0e4 * A * 0.5);
    bl.twist_moment[b] = level * 1e-4 * u(rng);
    bl.bending_moment[b] = vec(level * 2e-4);
    if (ductile && level > 1.0) bl.plastic_displacement_m[b] = 1.2 * kBreakPlastic * pos(rng);
  }
  bed.state.bonds.formed = true;
  bed.state.bonds.index(p.size());
  return bed;
}

void expect_close(const Vec3& a, const Vec3& b, const char* what, size_t bond) {
  const double scale = b.norm() + 1e-30;
  for (int e = 0; e < 3; ++e) EXPECT_NEAR(a[e], b[e], 1e-12 * scale) << what << " component " << e << " bond " << bond;
}

void check(unsigned seed, bool effects, bool advance, bool ductile = false) {
  Bed batched = random_bonds(seed, effects, ductile);
  Bed reference = random_bonds(seed, effects, ductile);
  const double dt = advance ? batched.model.time_step_s : 0.0;
  // the reference first, bond by bond (it marks the broken ones without removing them)
  int broke = 0, fast = 0, yielded = 0;
  for (size_t b = 0; b < reference.state.bonds.size(); ++b) {
    const double plastic_before = reference.state.bonds.plastic_displacement_m[b];
    const bool broken = evaluate_bond(reference.model, reference.state.particles, reference.state.bonds, b, dt);
    broke += broken;
    yielded += !broken && reference.state.bonds.plastic_displacement_m[b] > plastic_before;  // held at its strength
  }
  for (size_t q = 0; q < batched.state.particles.size(); q += 2) {  // the pair's spin about its axis over the step
    const Particles& p = batched.state.particles;
    const Vec3 n = (p.position[q] - p.position[q + 1]).normalized();
    const double angle = 0.5 * (p.angular_velocity[q] + p.angular_velocity[q + 1]).dot(n) * batched.model.time_step_s;
    fast += std::abs(angle) > kBondSeriesSpinLimit;
  }
  // the batched law keeps the broken bonds' forces at zero and removes them at the end: compare before the removal by
  // reading the bonds that stay against the reference's unbroken ones, in order
  Particles& p = batched.state.particles;
  for (size_t q = 0; q < p.size(); ++q) p.force[q] = p.torque[q] = Vec3::Zero();
  add_bond_forces(batched.model, p, batched.state.bonds, advance);
  const BondList& got = batched.state.bonds;
  const BondList& want = reference.state.bonds;
  EXPECT_EQ(got.broken_last, advance ? broke : 0);
  size_t g = 0;
  for (size_t b = 0; b < want.size(); ++b) {
    if (want.broken_now[b]) continue;
    ASSERT_LT(g, got.size());
    EXPECT_EQ(got.i[g], want.i[b]);
    expect_close(got.force_on_i[g], want.force_on_i[b], "force", b);
    expect_close(got.torque_on_i[g], want.torque_on_i[b], "torque on i", b);
    expect_close(got.torque_on_j[g], want.torque_on_j[b], "torque on j", b);
    expect_close(got.shear_force[g], want.shear_force[b], "shear force", b);
    expect_close(got.bending_moment[g], want.bending_moment[b], "bending moment", b);
    EXPECT_NEAR(got.normal_force[g], want.normal_force[b], 1e-12 * (std::abs(want.normal_force[b]) + 1e-30)) << b;
    EXPECT_NEAR(got.twist_moment[g], want.twist_moment[b], 1e-12 * (std::abs(want.twist_moment[b]) + 1e-30)) << b;
    EXPECT_EQ(got.plastic_displacement_m[g], want.plastic_displacement_m[b]) << b;  // the scalar law's, both
    ++g;
  }
  EXPECT_EQ(g, got.size());
  std::printf("%d of %zu bonds broke, %d yielded, %d spin past the series range about their axis\n", broke, want.size(),
              yielded, fast);
  if (advance) {
    EXPECT_GT(broke, ductile ? 3 : 10) << "bonds that break";
    EXPECT_LT(broke, 100);
    if (ductile) {
      EXPECT_GT(yielded, 10) << "bonds that yield and hold";
    } else {
      EXPECT_EQ(yielded, 0);
    }
    EXPECT_GT(fast, 10) << "bonds spinning beyond the series' range (the scalar law's)";
  }
}

TEST(BondBatch, MatchesTheScalarLawOverAStep) { check(31, false, true); }

TEST(BondBatch, MatchesTheScalarLawWithConfinementAndRateEffects) { check(32, true, true); }

TEST(BondBatch, MatchesTheScalarLawWithoutAStep) { check(33, false, false); }

TEST(BondBatch, MatchesTheScalarLawWithDuctileBondsThatYieldOrBreak) { check(34, true, true, /*ductile=*/true); }

}  // namespace
