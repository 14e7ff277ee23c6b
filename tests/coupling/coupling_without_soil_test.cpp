// The coupling with no particles: the machine must move exactly as Bullet alone moves it.
#include <gtest/gtest.h>

#include <numbers>

#include "coupled_fixtures.h"

namespace rollsim::coupling {
namespace {

using fixtures::one_roller_rig;

void expect_same_bits(const mbd::Machine& a, const mbd::Machine& b) {
  for (std::size_t body = 0; body < a.body_count(); ++body) {
    const mbd::BodyState sa = a.body_state(body), sb = b.body_state(body);
    for (int i = 0; i < 3; ++i) {
      ASSERT_EQ(sa.pose.position[i], sb.pose.position[i]) << a.body_name(body) << " t = " << a.time_s();
      ASSERT_EQ(sa.velocity[i], sb.velocity[i]) << a.body_name(body);
      ASSERT_EQ(sa.angular_velocity[i], sb.angular_velocity[i]) << a.body_name(body);
    }
    ASSERT_EQ(sa.pose.orientation.coeffs(), sb.pose.orientation.coeffs()) << a.body_name(body);
  }
  ASSERT_EQ(a.roller_drive_torque_N_m(0), b.roller_drive_torque_N_m(0));
}

class WithoutSoil : public ::testing::TestWithParam<int> {};

TEST_P(WithoutSoil, RollerOnARigidPlaneMovesExactlyAsInBulletAlone) {
  const int k = GetParam();
  const double dem_dt = 1.5e-4;
  const double target = 290.0 * 2 * std::numbers::pi / 60.0;
  auto rig = one_roller_rig(0.1, 0.05, 0.0, 0.065, 0.1, 5.0, {mbd::RollerDrive::Kind::motor, target, 20.0}, 0.01);
  rig.machine.tractor = {0.47, 0.02, 0.05};
  rig.machine.hitch.pitch_min_rad = -0.3;  // let it pitch: more of Bullet in play
  rig.machine.hitch.pitch_max_rad = 0.3;
  mbd::WorldSettings world = fixtures::world_with_gravity();
  world.ground = mbd::RigidGround{0.0, 0.3};

  dem::Model model = fixtures::soil_and_steel(0.4, 0.1, 0.3);
  model.domain_hi = dem::Vec3(2.0, 0.2, 0.5);
  model.time_step_s = dem_dt;
  CouplingSettings settings;
  settings.substeps = k;
  CoSimulation cosim(model, dem::State{}, rig.machine, world, rig.coupled, settings);

  world.time_step_s = k * dem_dt;
  mbd::Machine alone(rig.machine, world);
  ASSERT_EQ(cosim.coupling_step_s(), alone.time_step_s());
  while (cosim.time_s() < 0.2) {
    cosim.step();
    alone.step();
    ASSERT_NO_FATAL_FAILURE(expect_same_bits(cosim.machine(), alone));
  }
  // it did something: fell onto the plane, is towed and spins
  EXPECT_GT(cosim.machine().body_state(mbd::Machine::kTractor).velocity.x(), 0.4);
  EXPECT_GT(cosim.machine().roller_speed_rad_s(0), 1.0);
  EXPECT_EQ(cosim.exchange(0).force_N, dem::Vec3::Zero());
  // and the DEM wall followed the roller
  const mbd::Pose shape = cosim.machine().shape_pose(mbd::Machine::roller_body(0));
  EXPECT_LT((cosim.dem().state().walls[cosim.wall_of(0)].position - shape.position).norm(), 0.47 * k * dem_dt);
}

INSTANTIATE_TEST_SUITE_P(Substeps, WithoutSoil, ::testing::Values(1, 7));

}  // namespace
}  // namespace rollsim::coupling
