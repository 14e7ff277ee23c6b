// A settled bed's wall reaction equals its weight (within 1 %).
#include <gtest/gtest.h>

#include <cstdio>

#include "dem/energy.h"
#include "test_models.h"

using namespace rollsim::dem;

TEST(SettledBed, WallReactionEqualsWeight) {
  Model m = fixtures::two_material_model({0.45, 0.32, 0.10});
  m.gravity = Vec3(0, 0, -9.81);
  m.time_step_s = 1e-4;
  m.domain_lo = Vec3(-0.01, -0.01, -0.01);
  m.domain_hi = Vec3(0.11, 0.11, 0.3);
  fixtures::add_open_box(m, 0.1, 0.1, 1);
  State s = fixtures::random_packing(1000, 0.005, 0.1, 0.1, 0.25, 2);
  Simulation sim(std::move(m), std::move(s));
  double weight = 0;
  for (double mass : sim.state().particles.mass) weight += mass * 9.81;
  // settle until the kinetic energy is a millionth of the bed's potential energy scale
  double ke = 0;
  for (int block = 0; block < 40; ++block) {
    sim.advance(500);
    ke = compute_energy(sim.model(), sim.state()).kinetic_J();
    if (ke < 1e-6 * weight * 0.05) break;
  }
  // force of the walls on the particles, averaged over 0.05 s to remove the bed's elastic rocking
  Vec3 reaction = Vec3::Zero();
  const int samples = 500;
  for (int k = 0; k < samples; ++k) {
    sim.step();
    for (const auto& w : sim.state().walls) reaction -= w.force / samples;
  }
  std::printf("settled bed: weight %.6f N, wall reaction %.6f N (error %.4f %%), KE %.3g J\n", weight, reaction.z(),
              100 * (reaction.z() / weight - 1), ke);
  EXPECT_NEAR(reaction.z() / weight, 1.0, 0.01);
  EXPECT_LT(std::abs(reaction.x()) + std::abs(reaction.y()), 0.01 * weight);  // side walls push both ways
}
