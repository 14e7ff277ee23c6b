// The blow-up monitor (dem/blowup_monitor.h), one test per class: a NaN velocity, a sphere outside the
// domain, two spheres overlapping by 40 % of their radius, and a kinetic energy that jumps 10^4-fold; each
// names the particle, the time and step, and the likely cause. A sound state (a settled pair at rest, a bed
// falling from rest) passes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dem/blowup_monitor.h"
#include "test_models.h"

using namespace rollsim::dem;

namespace {

constexpr double kR = 0.005;  // m

// Two soil spheres `gap_m` apart (negative: overlapping) on the x axis, ids 10 and 11, forces computed.
Simulation two_spheres(double gap_m, Vec3 gravity = Vec3::Zero()) {
  Model m = fixtures::two_material_model(PairProperties{0.5, 0.3, 0.1});
  m.gravity = gravity;
  m.time_step_s = 1e-5;
  State s;
  s.particles.add(10, Vec3(0, 0, 0), kR, fixtures::soil().density_kg_m3, 0);
  s.particles.add(11, Vec3(2 * kR + gap_m, 0, 0), kR, fixtures::soil().density_kg_m3, 0);
  return Simulation(m, std::move(s));
}

std::size_t index_of(const State& s, ParticleId id) {
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.particles.id[i] == id) return i;
  return s.particles.size();
}

void expect_names_particle_time_and_cause(const BlowUp& b, ParticleId id, const State& s) {
  EXPECT_EQ(b.particle, id);
  EXPECT_EQ(b.step, s.step);
  EXPECT_NE(b.message.find("particle " + std::to_string(id)), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("(step " + std::to_string(s.step) + ")"), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("likely cause"), std::string::npos) << b.message;
  EXPECT_NE(b.message.find("Rayleigh time"), std::string::npos) << b.message;
}

}  // namespace

TEST(BlowUpMonitor, SoundStatesPass) {
  Simulation sim = two_spheres(-1e-6, Vec3(0, 0, -9.81));  // touching by a micrometre, falling from rest
  BlowUpMonitor monitor({}, 1e-4);
  for (int k = 0; k < 5; ++k) {
    EXPECT_FALSE(monitor.check(sim.model(), sim.state())) << "check " << k;
    sim.advance(10);
  }
}

TEST(BlowUpMonitor, NonFiniteVelocityNamesTheParticle) {
  Simulation sim = two_spheres(1e-3);
  sim.advance(3);
  sim.state().particles.velocity[index_of(sim.state(), 11)].y() = std::numeric_limits<double>::quiet_NaN();
  BlowUpMonitor monitor({}, 1e-4);
  const auto b = monitor.check(sim.model(), sim.state());
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, "non_finite");
  expect_names_particle_time_and_cause(*b, 11, sim.state());
}

TEST(BlowUpMonitor, SphereOutsideTheDomainNamesWhere) {
  Simulation sim = two_spheres(1e-3);
  sim.state().particles.position[index_of(sim.state(), 10)] = Vec3(0, 0, 1.5);  // domain to z = 1 m
  BlowUpMonitor monitor({}, 1e-4);
  const auto b = monitor.check(sim.model(), sim.state());
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, "outside_domain");
  EXPECT_EQ(b->position, Vec3(0, 0, 1.5));
  expect_names_particle_time_and_cause(*b, 10, sim.state());
  EXPECT_NE(b->message.find("(0, 0, 1.5) m"), std::string::npos) << b->message;
}

TEST(BlowUpMonitor, OverlapBeyondTheLimitNamesBothSpheres) {
  BlowUpLimits limits;
  limits.max_overlap_fraction = 0.3;
  {
    Simulation sound = two_spheres(-0.25 * kR);  // 25 %: deep, but within the limit
    BlowUpMonitor monitor(limits, 1e-4);
    EXPECT_FALSE(monitor.check(sound.model(), sound.state()));
  }
  Simulation sim = two_spheres(-0.4 * kR);
  BlowUpMonitor monitor(limits, 1e-4);
  const auto b = monitor.check(sim.model(), sim.state());
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, "overlap");
  expect_names_particle_time_and_cause(*b, 10, sim.state());
  EXPECT_NE(b->message.find("overlaps particle 11 by 0.4 of the smaller radius"), std::string::npos) << b->message;
}

TEST(BlowUpMonitor, KineticEnergyJumpNamesTheFastestSphereAndTheTimeStep) {
  Simulation sim = two_spheres(1e-3);
  auto& p = sim.state().particles;
  p.velocity[0] = Vec3(0.01, 0, 0);
  p.velocity[1] = Vec3(-0.01, 0, 0);
  BlowUpMonitor monitor({}, 2e-5);  // dt 1e-5 s is half the Rayleigh time: above the stable 0.4
  EXPECT_FALSE(monitor.check(sim.model(), sim.state()));
  sim.advance(10);
  EXPECT_FALSE(monitor.check(sim.model(), sim.state()));  // nothing changed: no jump
  p.velocity[index_of(sim.state(), 11)] = Vec3(0, 0, 5.0);  // 10^5 x the energy of 0.01 m/s
  const auto b = monitor.check(sim.model(), sim.state());
  ASSERT_TRUE(b);
  EXPECT_EQ(b->kind, "kinetic_energy");
  expect_names_particle_time_and_cause(*b, 11, sim.state());
  EXPECT_NE(b->message.find("0.50 x the Rayleigh time"), std::string::npos) << b->message;
  EXPECT_NE(b->message.find("time.step_s <="), std::string::npos) << b->message;
}
