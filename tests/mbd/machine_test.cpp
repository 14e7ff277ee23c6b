// The machine in Bullet alone: poses at t = 0, masses read back, exact free fall, the tractor's
// prescribed motion, motors with a torque limit, rolling on a rigid plane.
#include "mbd/machine.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "machine_fixtures.h"

namespace rollsim::mbd {
namespace {

using fixtures::one_roller_machine;

WorldSettings world(double dt, Vec3 g = Vec3(0, 0, -9.81)) {
  WorldSettings w;
  w.time_step_s = dt;
  w.gravity_m_s2 = g;
  return w;
}

TEST(Machine, BodiesStartWhereTheSpecPutsThem) {
  MachineSpec spec = one_roller_machine();
  spec.tractor.speed_m_s = 0.47;
  const Machine m(spec, world(1e-3));
  ASSERT_EQ(m.body_count(), 4u);
  EXPECT_EQ(m.body_name(Machine::roller_body(0)), "roller");
  const Pose roller = m.shape_pose(Machine::roller_body(0));
  EXPECT_LT((roller.position - spec.rollers[0].shape_pose.position).norm(), 1e-12);
  EXPECT_LT(roller.orientation.angularDistance(spec.rollers[0].shape_pose.orientation), 1e-12);
  const Pose frame = m.shape_pose(Machine::kFrame);
  EXPECT_LT((frame.position - spec.frame.shape_pose.position).norm(), 1e-12);
  EXPECT_LT((m.body_state(Machine::kTractor).pose.position - spec.hitch.pivot_m).norm(), 1e-12);
  // at t = 0 every body moves with the tractor
  for (std::size_t b = 0; b < m.body_count(); ++b) {
    EXPECT_LT((m.body_state(b).velocity - Vec3(0.47, 0, 0)).norm(), 1e-12) << m.body_name(b);
    EXPECT_LT(m.body_state(b).angular_velocity.norm(), 1e-12) << m.body_name(b);
  }
}

TEST(Machine, BulletHoldsTheSpecMassesAndPrincipalInertias) {
  MachineSpec spec = one_roller_machine();
  // a frame with products of inertia: Bullet gets its principal moments in a rotated body frame
  spec.frame.body.inertia_kg_m2 << 2.0, 0.3, 0.1, 0.3, 1.5, -0.2, 0.1, -0.2, 1.0;
  const Machine m(spec, world(1e-3));
  const std::size_t roller = Machine::roller_body(0);
  EXPECT_DOUBLE_EQ(m.bullet_mass_kg(roller), spec.rollers[0].body.mass_kg);
  EXPECT_LT((m.bullet_inertia_kg_m2(roller) - spec.rollers[0].body.inertia_kg_m2.diagonal()).norm(), 1e-12);
  EXPECT_DOUBLE_EQ(m.bullet_mass_kg(Machine::kFrame), 20.0);
  // the body-frame inertia rotated back to the shape axes is the spec's tensor
  const Vec3 d = m.bullet_inertia_kg_m2(Machine::kFrame);
  const Mat3 R = m.body_frame(Machine::kFrame).shape_in_body.orientation.conjugate().toRotationMatrix();
  const Mat3 back = R * d.asDiagonal() * R.transpose();
  EXPECT_LT((back - spec.frame.body.inertia_kg_m2).norm(), 1e-12);
  // the body frame's origin is the centre of mass, wherever the shape frame is
  EXPECT_LT((m.body_state(Machine::kFrame).pose.position - spec.frame.shape_pose.position).norm(), 1e-12);
}

TEST(Machine, ImplementFallsExactlyAsSemiImplicitEulerWithoutDamping) {
  const double dt = 1e-3, g = 9.81;
  Machine m(one_roller_machine(), world(dt));
  for (int n = 1; n <= 100; ++n) {
    m.step();
    // v_n = -g n dt, z_n = sum v_k dt = -g dt^2 n (n + 1) / 2
    ASSERT_NEAR(m.hitch_velocity_m_s(), -g * n * dt, 1e-12) << n;
    ASSERT_NEAR(m.hitch_travel_m(), -g * dt * dt * n * (n + 1) / 2.0, 1e-12) << n;
  }
  EXPECT_NEAR(m.pitch_rad(), 0.0, 1e-12);  // nothing pitches it: the frame hangs on its pivot
}

TEST(Machine, TractorFollowsItsPrescribedMotion) {
  MachineSpec spec = one_roller_machine();
  spec.tractor = {0.47, 0.05, 0.2};
  spec.hitch.travel_min_m = 0.0;  // rests on its stop: the tractor carries the implement
  spec.hitch.pitch_min_rad = spec.hitch.pitch_max_rad = 0.0;
  Machine m(spec, world(1e-3));
  for (int n = 0; n < 400; ++n) {
    m.step();
    const double t = m.time_s();
    const BodyState tractor = m.body_state(Machine::kTractor);
    ASSERT_NEAR(tractor.pose.position.x(), spec.hitch.pivot_m.x() + spec.tractor.distance_m(t), 1e-12) << t;
    ASSERT_NEAR(tractor.velocity.x(), spec.tractor.speed_at(t), 1e-12) << t;
  }
  EXPECT_NEAR(m.body_state(Machine::kTractor).velocity.x(), 0.47, 1e-12);
  EXPECT_NEAR(m.body_state(Machine::roller_body(0)).velocity.x(), 0.47, 1e-6);
}

TEST(Machine, TractorPullDuringTheRampIsTheCarriedMassTimesItsAcceleration) {
  MachineSpec spec = one_roller_machine();
  spec.tractor = {0.5, 0.0, 0.5};  // 1 m/s^2
  spec.hitch.travel_min_m = 0.0;
  spec.hitch.pitch_min_rad = spec.hitch.pitch_max_rad = 0.0;
  Machine m(spec, world(1e-3, Vec3::Zero()));
  for (int n = 0; n < 100; ++n) m.step();
  const double carried = 5.0 + 20.0 + spec.rollers[0].body.mass_kg;
  EXPECT_NEAR(m.tractor_pull_N(), carried * 1.0, 1e-3 * carried);
}

TEST(Machine, MotorReachesItsSpeedAtTheTorqueLimit) {
  const double target = 290.0 * 2 * std::numbers::pi / 60.0, limit = 2.0, dt = 1e-3;
  MachineSpec spec = one_roller_machine({RollerDrive::Kind::motor, target, limit});
  spec.hitch.pitch_min_rad = spec.hitch.pitch_max_rad = 0.0;  // the frame cannot turn back against the motor
  Machine m(spec, world(dt, Vec3::Zero()));
  const double I = spec.rollers[0].body.inertia_kg_m2(2, 2);
  const double spin_up_s = I * target / limit;
  int n = 0;
  for (; m.time_s() < 0.5 * spin_up_s; ++n) {
    m.step();
    ASSERT_NEAR(m.roller_drive_torque_N_m(0), limit, 1e-9 * limit) << n;  // saturated
  }
  EXPECT_NEAR(m.roller_speed_rad_s(0), limit / I * m.time_s(), 1e-6 * target);
  while (m.time_s() < 1.5 * spin_up_s) m.step();
  EXPECT_NEAR(m.roller_speed_rad_s(0), target, 1e-9 * target);
  EXPECT_NEAR(m.roller_drive_torque_N_m(0), 0.0, 1e-9 * limit);  // no load at speed
  // the body's spin about world +y is the joint speed (positive: rolling forward)
  EXPECT_NEAR(m.body_state(Machine::roller_body(0)).angular_velocity.y(), target, 1e-9 * target);
}

TEST(Machine, FreeRollerTowedOverARigidPlaneRollsWithoutSlip) {
  MachineSpec spec = one_roller_machine();
  spec.tractor = {0.47, 0.1, 0.2};
  WorldSettings w = world(1e-3);
  w.ground = RigidGround{0.0, 0.8};
  Machine m(spec, w);
  while (m.time_s() < 1.0) m.step();
  const double r = 0.065;
  EXPECT_NEAR(m.roller_speed_rad_s(0), 0.47 / r, 0.01 * 0.47 / r);
  // it rests on the plane: its axle 65 mm up (Bullet keeps a small penetration)
  EXPECT_NEAR(m.shape_pose(Machine::roller_body(0)).position.z(), r, 2e-3);
}

TEST(Machine, DrivenRollerOnARigidPlaneReachesTheMotorSpeedWhenFrictionAllows) {
  const double target = 290.0 * 2 * std::numbers::pi / 60.0;
  MachineSpec spec = one_roller_machine({RollerDrive::Kind::motor, target, 50.0});
  WorldSettings w = world(1e-3);
  // Bullet multiplies the two frictions: 0.8 x 0.3 = 0.24. The trailing arm self-locks above
  // mu = 0.2 / 0.5 = 0.4 (friction pushes the roller down along its arc): the 0.8 x 0.8 contact jams.
  w.ground = RigidGround{0.0, 0.3};
  Machine m(spec, w);
  while (m.time_s() < 1.0) m.step();
  EXPECT_NEAR(m.roller_speed_rad_s(0), target, 1e-6 * target);
  // sliding on the plane: the motor holds the speed against kinetic friction, below its limit
  EXPECT_GT(m.roller_drive_torque_N_m(0), 0.5);
  EXPECT_LT(m.roller_drive_torque_N_m(0), 50.0);

  w.ground = RigidGround{0.0, 0.8};
  Machine jammed(spec, w);
  while (jammed.time_s() < 1.0) jammed.step();
  EXPECT_LT(std::abs(jammed.roller_speed_rad_s(0)), 1e-3 * target);
  EXPECT_NEAR(jammed.roller_drive_torque_N_m(0), 50.0, 1e-9);
}

// A vertical push at the hitch pivot lifts the slider and the frame, which pitches about the pivot (the
// roller spins freely about a parallel axis, so it pitches as a point mass). With q = (z, theta):
// M = [[m_s + m, -m dx], [-m dx, m (dx^2 + dz^2) + I_c]], m_eff = det M / M_11.
TEST(Machine, EffectiveMassIsTheArticulatedOne) {
  const MachineSpec spec = one_roller_machine();
  const Machine m(spec, world(1e-3));
  const double ms = spec.hitch.slider_mass_kg, mf = spec.frame.body.mass_kg, mr = spec.rollers[0].body.mass_kg;
  const Vec3 pivot = spec.hitch.pivot_m, xf = spec.frame.shape_pose.position, xr = spec.rollers[0].shape_pose.position;
  const double mass = mf + mr;
  const Vec3 com = (mf * xf + mr * xr) / mass;
  const auto sq_xz = [](const Vec3& d) { return d.x() * d.x() + d.z() * d.z(); };
  const double Ic = spec.frame.body.inertia_kg_m2(1, 1) + mf * sq_xz(xf - com) + mr * sq_xz(xr - com);
  const double dx = com.x() - pivot.x(), d2 = sq_xz(com - pivot);
  const double expected = ms + mass - mass * mass * dx * dx / (mass * d2 + Ic);
  // (the tractor is 1e6 times heavier than what it carries, not infinitely: hence 1e-6)
  EXPECT_NEAR(m.effective_mass_kg(Machine::kHitch, pivot, Vec3::UnitZ()), expected, 1e-6 * expected);
  // nothing lets the roller move sideways
  EXPECT_GT(m.effective_mass_kg(Machine::roller_body(0), xr, Vec3::UnitY()), 1e12);
  // a tangential push at the roller's bottom also spins it: lighter than a push through its centre
  const Vec3 bottom = xr - Vec3(0, 0, 0.065);
  EXPECT_LT(m.effective_mass_kg(Machine::roller_body(0), bottom, Vec3::UnitX()),
            m.effective_mass_kg(Machine::roller_body(0), xr, Vec3::UnitX()));
}

TEST(Machine, RefusesBadSpecs) {
  MachineSpec spec = one_roller_machine();
  spec.rollers[0].body.mass_kg = -1;
  EXPECT_THROW(Machine(spec, world(1e-3)), std::invalid_argument);
  spec = one_roller_machine({RollerDrive::Kind::motor, 10.0, 0.0});
  EXPECT_THROW(Machine(spec, world(1e-3)), std::invalid_argument);
  spec = one_roller_machine();
  spec.rollers[0].body.inertia_kg_m2(0, 0) = 10.0;  // I1 + I2 < I3
  EXPECT_THROW(Machine(spec, world(1e-3)), std::invalid_argument);
  EXPECT_THROW(Machine(one_roller_machine(), world(0.0)), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::mbd
