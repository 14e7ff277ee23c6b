// Energy across the coupling: a driven roller's motor power (Bullet) against the rate of work the roller
// does on the soil (DEM, -(F . v + T . w) every substep), over a steady stretch.
#include <gtest/gtest.h>

#include <cstdio>
#include <numbers>

#include "coupled_fixtures.h"

namespace rollsim::coupling {
namespace {

TEST(DrivenRoller, MeanMotorPowerEqualsTheMeanRateOfWorkOnTheSoil) {
  const fixtures::Bed bed = fixtures::settled_bed(0.20, 0.12, 1900, 0.35);
  const double speed = 290.0 * 2 * std::numbers::pi / 60.0;
  auto rig = fixtures::one_roller_rig(0.5 * bed.length_m, 0.5 * bed.width_m, bed.surface_z_m, 0.065, 0.08, 0.0,
                                      {mbd::RollerDrive::Kind::motor, speed, 20.0}, 0.001);
  CouplingSettings settings;
  settings.substeps = 10;
  CoSimulation cosim(bed.model, bed.state, rig.machine, fixtures::world_with_gravity(), rig.coupled, settings);
  const double steady_from = 0.15, until = 0.45;
  double motor_J = 0.0, soil_J = 0.0, gravity_J = 0.0;
  const double weight = fixtures::carried_mass_kg(rig.machine) * 9.81;
  while (cosim.time_s() < until) {
    const double soil_before = cosim.exchange(0).work_on_soil_J;
    const double z_before = cosim.machine().hitch_travel_m();
    cosim.step();
    if (cosim.time_s() <= steady_from + 1e-12) continue;
    const double h = cosim.coupling_step_s();
    motor_J += cosim.machine().roller_drive_torque_N_m(0) * cosim.machine().roller_speed_rad_s(0) * h;
    soil_J += cosim.exchange(0).work_on_soil_J - soil_before;
    gravity_J += weight * (z_before - cosim.machine().hitch_travel_m());  // the machine sinking
  }
  const double span = until - steady_from;
  std::printf("motor %.3f W, soil %.3f W, gravity %.3f W, speed %.3f rad/s, torque %.3f N m\n", motor_J / span,
              soil_J / span, gravity_J / span, cosim.machine().roller_speed_rad_s(0),
              cosim.machine().roller_drive_torque_N_m(0));
  EXPECT_NEAR(cosim.machine().roller_speed_rad_s(0), speed, 1e-6 * speed);  // held, below the torque limit
  EXPECT_GT(motor_J / span, 10.0);
  // Spinning in place the roller digs in, so the soil gets the motor's work and gravity's (the machine
  // sinking, a few per cent). The spin is steady, so nothing is stored: the motor's power is what the soil
  // takes beyond gravity's share (within 0.2 % when this was written).
  EXPECT_NEAR(motor_J, soil_J - gravity_J, 0.05 * motor_J);
  EXPECT_NEAR(motor_J, soil_J - gravity_J, 0.01 * motor_J);
  EXPECT_GT(gravity_J, 0.0);
}

}  // namespace
}  // namespace rollsim::coupling
