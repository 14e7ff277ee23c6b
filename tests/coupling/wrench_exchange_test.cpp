// The wrench Bullet receives is minus what the particles feel from the roller: Newton's third law across
// the two solvers, substep by substep, force and torque.
#include <gtest/gtest.h>

#include "coupled_fixtures.h"

namespace rollsim::coupling {
namespace {

TEST(WrenchExchange, BulletReceivesMinusTheSumOfTheContactForcesOnTheParticles) {
  fixtures::Bed bed = fixtures::settled_bed(0.20, 0.10, 1000, 0.15);
  // the roller starts 3 mm into the bed so it pushes on many particles at once
  auto rig = fixtures::one_roller_rig(0.10, 0.05, bed.surface_z_m - 0.003, 0.065, 0.06, 0.0,
                                      {mbd::RollerDrive::Kind::motor, 5.0, 10.0});
  rig.machine.tractor = {0.47, 0.0, 0.0};
  CouplingSettings settings;
  settings.substeps = 4;
  CoSimulation cosim(bed.model, bed.state, rig.machine, fixtures::world_with_gravity(), rig.coupled, settings);

  // Independently of the wall sums: every particle's force less its weight is what the walls push it
  // with (pair forces cancel in pairs); the roller's share is that less what the box walls report.
  dem::Vec3 force_sum = dem::Vec3::Zero(), torque_sum = dem::Vec3::Zero();
  double scale = 0.0;
  mbd::BodyState start;  // the roller at the start of the coupling step
  cosim.on_substep([&](const CoSimulation& cs, int j) {
    const dem::State& s = cs.dem().state();
    const dem::Model& m = cs.dem().model();
    // the roller's centre of mass at this substep, on Bullet's constant-velocity prediction
    const dem::Vec3 c = start.pose.position + j * m.time_step_s * start.velocity;
    dem::Vec3 f = dem::Vec3::Zero(), t = dem::Vec3::Zero();
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const dem::Vec3 from_contacts = s.particles.force[i] - s.particles.mass[i] * m.gravity;
      f += from_contacts;
      t += (s.particles.position[i] - c).cross(from_contacts) + s.particles.torque[i];
    }
    for (std::size_t w = 0; w < s.walls.size(); ++w) {
      if (w == cs.wall_of(0)) continue;
      f += s.walls[w].force;
      t += s.walls[w].torque + (s.walls[w].torque_reference - c).cross(s.walls[w].force);
    }
    force_sum -= f;  // on the roller: minus what the particles got from it
    torque_sum -= t;
    scale = std::max(scale, s.walls[cs.wall_of(0)].force.norm());
  });
  int checked = 0;
  for (int n = 0; n < 60; ++n) {
    force_sum.setZero();
    torque_sum.setZero();
    start = cosim.machine().body_state(cosim.body_of(0));
    cosim.step();
    const BodyExchange& e = cosim.exchange(0);
    if (e.force_N.norm() == 0.0) continue;
    ++checked;
    EXPECT_LT((e.force_N - force_sum / settings.substeps).norm(), 1e-9 * scale) << n;
    EXPECT_LT((e.torque_N_m - torque_sum / settings.substeps).norm(), 1e-9 * scale * 0.065) << n;
  }
  EXPECT_GT(checked, 50);
  EXPECT_GT(scale, 10.0);  // the roller did press on the bed
}

}  // namespace
}  // namespace rollsim::coupling
