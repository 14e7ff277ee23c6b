// The reduced mass of a pair, and fixed particles (inverse mass 0) in contact with each other: a penetrometer's
// frozen shell is such a set. Their contact is not damped (m* = 0) and neither moves; a free sphere resting on them
// feels them as it would a wall of spheres.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/particles.h"
#include "dem/simulation.h"
#include "tests/dem/test_models.h"

using namespace rollsim::dem;

TEST(PairReducedMass, OfTwoFreeOneFixedAndTwoFixedParticles) {
  EXPECT_DOUBLE_EQ(pair_reduced_mass(1.0 / 2.0, 1.0 / 2.0), 1.0);
  EXPECT_DOUBLE_EQ(pair_reduced_mass(1.0 / 3.0, 0.0), 3.0);  // against a fixed one: the free one's mass
  EXPECT_EQ(pair_reduced_mass(0.0, 0.0), 0.0);
}

TEST(PairReducedMass, FixedSpheresPressedTogetherStayFiniteAndInPlace) {
  Model m = fixtures::two_material_model({0.45, 0.32, 0.10, 0.0});
  m.gravity = Vec3(0, 0, -9.81);
  m.domain_lo = Vec3(-0.1, -0.1, -0.1);
  m.domain_hi = Vec3(0.1, 0.1, 0.1);
  m.time_step_s = 1e-5;
  m.finalize();
  State s;
  // two fixed spheres overlapping by 1 mm, and a free one resting in the groove above them
  s.particles.add(0, Vec3(-0.0045, 0, 0), 0.005, 2680.0, 0);
  s.particles.add(1, Vec3(0.0045, 0, 0), 0.005, 2680.0, 0);
  s.particles.add(2, Vec3(0, 0, 0.0085), 0.005, 2680.0, 0);
  for (int k : {0, 1}) {
    s.particles.inv_mass[static_cast<size_t>(k)] = 0.0;
    s.particles.inv_inertia[static_cast<size_t>(k)] = 0.0;
  }
  Simulation sim(m, std::move(s));
  sim.advance(2000);
  const Particles& p = sim.state().particles;
  EXPECT_EQ(p.position[0], Vec3(-0.0045, 0, 0));
  EXPECT_EQ(p.position[1], Vec3(0.0045, 0, 0));
  EXPECT_TRUE(p.velocity[0].isZero() && p.velocity[1].isZero());
  for (const Vec3& x : p.position) EXPECT_TRUE(x.allFinite());
  EXPECT_TRUE(p.velocity[2].allFinite());
  EXPECT_GT(p.position[2].z(), 0.0);  // held up by the two, not through them
}
