// Newton's third law between particles and walls, energy conservation for elastic frictionless spheres,
// and results independent of the number of threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <cstring>
#include <functional>
#include <random>

#include "dem/energy.h"
#include "dem/parallel.h"
#include "test_models.h"

using namespace rollsim::dem;

namespace {

Simulation box_of_spheres(const PairProperties& props, const ContactLaw& law, std::int64_t n, double dt,
                          std::uint64_t seed, double height = 0.1, double side = 0.1) {
  Model m = fixtures::two_material_model(props, law);
  m.gravity = Vec3(0, 0, -9.81);
  m.time_step_s = dt;
  m.domain_lo = Vec3(-0.01, -0.01, -0.01);
  m.domain_hi = Vec3(side + 0.01, side + 0.01, 0.3);
  fixtures::add_open_box(m, side, side, 1);
  State s = fixtures::random_packing(n, 0.005, side, side, height, seed);
  return Simulation(std::move(m), std::move(s));
}

std::uint64_t state_hash(const State& s) {
  // FNV-1a over the bytes of positions and velocities, in stable-id order
  std::vector<size_t> by_id(s.particles.size());
  for (size_t i = 0; i < s.particles.size(); ++i) by_id[static_cast<size_t>(s.particles.id[i])] = i;
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const Vec3& v) {
    unsigned char bytes[sizeof(double) * 3];
    std::memcpy(bytes, v.data(), sizeof bytes);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  };
  for (size_t i : by_id) {
    mix(s.particles.position[i]);
    mix(s.particles.velocity[i]);
    mix(s.particles.angular_velocity[i]);
  }
  return h;
}

}  // namespace

TEST(Conservation, ForcesBetweenParticlesAndWallsBalance) {
  auto sim = box_of_spheres({0.45, 0.32, 0.0}, {}, 400, 1e-4, 3);
  sim.advance(1500);  // let them fall into a pile against the walls
  const auto& s = sim.state();
  Vec3 internal = Vec3::Zero();  // sum of contact forces on particles = total force - weight
  Vec3 moment = Vec3::Zero();    // about the origin
  double scale = 0;
  for (size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3 contact = s.particles.force[i] - s.particles.mass[i] * sim.model().gravity;
    internal += contact;
    moment += s.particles.position[i].cross(contact) + s.particles.torque[i];
    scale += contact.norm();
  }
  Vec3 on_walls = Vec3::Zero(), wall_moment = Vec3::Zero();
  for (const auto& w : s.walls) {
    on_walls += w.force;
    wall_moment += w.torque + w.torque_reference.cross(w.force);
  }
  ASSERT_GT(scale, 0.1);
  EXPECT_LT((internal + on_walls).norm() / scale, 1e-12) << "particles " << internal.transpose() << " walls "
                                                         << on_walls.transpose();
  EXPECT_LT((moment + wall_moment).norm() / (scale * 0.1), 1e-10);
}

TEST(Conservation, EnergyDriftOfElasticFrictionlessSpheresIsBelowHalfAPercent) {
  ContactLaw law = fixtures::law(DampingPart::HertzRestitution, TangentialPart::None, RollingPart::None);
  auto sim = box_of_spheres({1.0, 0.0, 0.0}, law, 300, 5e-5, 11, 0.1);
  // random initial velocities so that collisions happen all the time
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g(0.0, 0.3);
  for (auto& v : sim.state().particles.velocity) v = Vec3(g(rng), g(rng), g(rng));
  sim.refresh_forces();
  const double e0 = compute_energy(sim.model(), sim.state()).total_J();
  double worst = 0;
  for (int block = 0; block < 10; ++block) {
    sim.advance(1000);
    const double e = compute_energy(sim.model(), sim.state()).total_J();
    worst = std::max(worst, std::abs(e - e0) / std::abs(e0));
  }
  const auto e = compute_energy(sim.model(), sim.state());
  std::printf("energy drift over 1e4 steps: worst %.4f %% (kinetic %.4g J of total %.4g J)\n", 100 * worst,
              e.kinetic_J(), e.total_J());
  EXPECT_GT(e.kinetic_J(), 0.05 * std::abs(e0));  // still moving: the test exercises collisions
  EXPECT_LT(worst, 0.005);
}

TEST(Conservation, ResultIsIndependentOfThreadCount) {
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    // above kParallelMinItems, so the loops really run on several threads
    auto sim = box_of_spheres({0.45, 0.32, 0.1}, {}, 3000, 1e-4, 21, 0.2, 0.2);
    sim.advance(600);
    return state_hash(sim.state());
  };
  static_assert(3000 >= kParallelMinItems);
  const auto one = run(1);
  const auto two = run(2);
  const auto three = run(3);
  omp_set_num_threads(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
}

// The same with JKR cohesion in the batched kernel (adhesive pairs touching and apart within delta_c, EDEM's rolling
// convention), in each of JKR's conventions.
TEST(Conservation, ResultIsIndependentOfThreadCountWithJkrContacts) {
  auto run = [](int threads, JkrConvention convention, double gamma) {
    omp_set_num_threads(threads);
    ContactLaw law = fixtures::law(DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip,
                                   RollingPart::ConstantDirectionalTorque);
    law.cohesion = CohesionPart::Jkr;
    law.jkr_convention = convention;
    law.rolling_convention = RollingConvention::Edem;
    auto sim = box_of_spheres(PairProperties{0.45, 0.32, 0.1, gamma}, law, 3000, 1e-4, 23, 0.2, 0.2);
    sim.advance(600);
    return state_hash(sim.state());
  };
  for (const JkrConvention convention : {JkrConvention::Edem, JkrConvention::Hysteretic}) {
    const auto one = run(1, convention, 5.5);
    const auto two = run(2, convention, 5.5);
    const auto three = run(3, convention, 5.5);
    EXPECT_EQ(one, two);
    EXPECT_EQ(one, three);
    EXPECT_NE(one, run(1, convention, 0.0));  // the adhesion did act in these 600 steps
  }
  omp_set_num_threads(2);
}

// The same with the candidate effects' contact law: EEPA (plastic loading and unloading branches, a constant
// pull-off and an adhesive branch, whose contacts stay active beyond touching) and elastic-plastic rolling.
TEST(Conservation, ResultIsIndependentOfThreadCountWithPlasticAdhesiveContacts) {
  auto run = [](int threads, double plasticity_ratio) {
    omp_set_num_threads(threads);
    ContactLaw law = fixtures::law(DampingPart::HertzRestitution, TangentialPart::MindlinNoSlip,
                                   RollingPart::ElasticPlasticSpringDashpot);
    law.normal = NormalPart::Eepa;
    PairProperties props{0.45, 0.32, 0.1};
    props.eepa.plasticity_ratio = plasticity_ratio;
    props.eepa.pull_off_force_N = 0.005;
    props.eepa.adhesive_stiffness_N_m_x = 2.0e4;
    auto sim = box_of_spheres(props, law, 3000, 1e-4, 22, 0.2, 0.2);
    sim.advance(600);
    return state_hash(sim.state());
  };
  const auto one = run(1, 0.5);
  const auto two = run(2, 0.5);
  const auto three = run(3, 0.5);
  const auto elastic = run(1, 0.0);
  omp_set_num_threads(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, three);
  EXPECT_NE(one, elastic);  // the plastic branches did act in these 600 steps
}
