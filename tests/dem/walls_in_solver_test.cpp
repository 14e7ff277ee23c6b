// Walls inside the solver: a moving wall drags what rests on it, a meshed floor acts as the analytic
// floor does, and the wall wrench is reported about the chosen reference point.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "dem/geometry/shape_tessellation.h"
#include "test_models.h"

using namespace rollsim::dem;

namespace {

constexpr double kR = 0.005, kRho = 2680.0;

Model one_wall_model(const geometry::Shape& shape, const PairProperties& props, double dt) {
  Model m = fixtures::two_material_model(props);
  m.gravity = Vec3(0, 0, -9.81);
  m.time_step_s = dt;
  Wall w;
  w.name = "wall";
  w.shape = shape;
  w.material = 1;
  m.walls.push_back(w);
  return m;
}

// Contact duration of a sphere dropped at speed v on the wall (no gravity), s.
double impact_duration(Model m, double v) {
  m.gravity = Vec3::Zero();
  State s;
  s.particles.add(0, Vec3(0.01, 0.02, kR + 1e-6), kR, kRho, 0);
  s.particles.velocity[0] = Vec3(0, 0, -v);
  Simulation sim(std::move(m), std::move(s));
  bool touched = false;
  double t0 = 0;
  for (int k = 0; k < 200000; ++k) {
    sim.step();
    const bool touching = sim.state().walls[0].force.norm() > 0;
    if (touching && !touched) t0 = sim.state().time_s, touched = true;
    if (touched && !touching) return sim.state().time_s - t0;
  }
  return -1;
}

}  // namespace

TEST(WallsInSolver, ConveyorPlateSetsARestingSphereRollingAtTwoSeventhsOfItsSpeed) {
  // a 1 m x 1 m plate moving along +x at 0.1 m/s; the sphere starts at rest on it
  Model m = one_wall_model(geometry::RectanglePlate(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0.5, 0.5),
                           {0.45, 0.5, 0.0}, 2e-5);
  m.walls[0].motion.kind = WallMotion::Kind::Kinematic;
  m.walls[0].motion.velocity = Vec3(0.1, 0, 0);
  State s;
  s.particles.add(0, Vec3(0, 0, kR - 1e-6), kR, kRho, 0);
  Simulation sim(std::move(m), std::move(s));
  sim.advance(10000);  // 0.2 s: sliding friction 0.5 g makes the contact stick within ~0.01 s
  const auto& p = sim.state().particles;
  // Friction impulse J at the bottom point: v = J/m, |w| = J R / I, and the contact sticks when
  // v + R|w| = V, so v = 2V/7 and w_y = -5V/(7R); without rolling resistance it keeps rolling so.
  const double V = 0.1, arm = kR;
  std::printf("conveyor: v %.6f m/s (theory %.6f), w_y %.4f rad/s (theory %.4f)\n", p.velocity[0].x(), 2 * V / 7,
              p.angular_velocity[0].y(), -5 * V / (7 * arm));
  EXPECT_NEAR(p.velocity[0].x() / (2 * V / 7), 1.0, 0.01);
  EXPECT_NEAR(p.angular_velocity[0].y() / (-5 * V / (7 * arm)), 1.0, 0.01);
  EXPECT_NEAR(sim.state().walls[0].position.x(), 0.1 * 0.2, 1e-9);  // closed-form kinematic pose
}

TEST(WallsInSolver, MeshedFloorGivesTheAnalyticImpact) {
  const PairProperties elastic{1.0, 0.0, 0.0};
  const double analytic =
      impact_duration(one_wall_model(geometry::InfinitePlane(Vec3::Zero(), Vec3::UnitZ()), elastic, 1e-6), 0.5);
  // a box of 0.2 m side whose top face is z = 0, as a triangle mesh
  geometry::TriangleMesh box_mesh = geometry::tessellate(geometry::Box(Vec3(0.1, 0.1, 0.1)));
  Model meshed = one_wall_model(box_mesh, elastic, 1e-6);
  meshed.walls[0].position = Vec3(0, 0, -0.1);
  const double mesh = impact_duration(meshed, 0.5);
  std::printf("impact duration: plane %.6e s, mesh %.6e s\n", analytic, mesh);
  ASSERT_GT(analytic, 0);
  EXPECT_NEAR(mesh / analytic, 1.0, 1e-3);
}

TEST(WallsInSolver, WallTorqueIsAboutTheReferencePoint) {
  // a sphere resting on a plate at x = 0.2 m; torque about the origin is r x F with F the sphere's weight
  Model m = one_wall_model(geometry::RectanglePlate(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0.5, 0.5),
                           {0.45, 0.5, 0.0}, 2e-5);
  m.walls[0].torque_reference = Vec3::Zero();
  State s;
  s.particles.add(0, Vec3(0.2, 0.0, kR - 1e-6), kR, kRho, 0);
  Simulation sim(std::move(m), std::move(s));
  sim.advance(20000);  // settle the bounce
  const double weight = sim.state().particles.mass[0] * 9.81;
  const auto& w = sim.state().walls[0];
  EXPECT_NEAR(w.force.z() / -weight, 1.0, 1e-3);
  // F = (0, 0, -W) at x = 0.2: torque about the origin = r x F = (0, 0.2 W, 0)
  EXPECT_NEAR(w.torque.y() / (0.2 * weight), 1.0, 1e-3);
  EXPECT_NEAR(w.torque.x(), 0.0, 1e-6 * weight);
}

TEST(WallsInSolver, SpinningRollerDoesNotRebuildTheNeighbourListForItsSpin) {
  // a cylinder spinning about its own axis: its surface does not move, so no rebuilds are needed
  Model m = one_wall_model(geometry::Cylinder::solid(0.065, 0.3), {0.45, 0.5, 0.0}, 1e-5);
  m.gravity = Vec3::Zero();
  m.walls[0].motion.kind = WallMotion::Kind::Kinematic;
  m.walls[0].motion.angular_velocity = Vec3(0, 0, 290 * 2 * M_PI / 60);
  State s;
  s.particles.add(0, Vec3(0.2, 0.0, 0.0), kR, kRho, 0);
  Simulation sim(std::move(m), std::move(s));
  const auto before = sim.neighbors().stats().rebuilds;
  sim.advance(2000);
  EXPECT_EQ(sim.neighbors().stats().rebuilds, before);
}
