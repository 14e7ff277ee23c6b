// One shape, two solvers: what Bullet holds for a roller is dem/geometry's mass properties, the DEM wall
// is the same shape, and Bullet's collision shape rests on a plane where the geometry says it should.
#include "coupling/body_geometry.h"

#include <gtest/gtest.h>

#include <numbers>

#include "coupled_fixtures.h"
#include "dem/geometry/roller_geometry.h"

namespace rollsim::coupling {
namespace {

namespace geo = dem::geometry;

geo::RollerSpec pressure_roller() {  // 130 mm drum, 0.6 m long, 5 mm wall
  geo::RollerSpec s;
  s.kind = geo::RollerKind::cylinder;
  s.radius_m = 0.065;
  s.length_m = 0.6;
  s.wall_thickness_m = 0.005;
  return s;
}
geo::RollerSpec cone_roller() {  // 450 mm large end, 55 degree half-angle, solid
  geo::RollerSpec s;
  s.kind = geo::RollerKind::cone;
  s.radius_m = 0.225;
  s.half_angle_deg = 55.0;
  return s;
}
geo::RollerSpec ribbed_frustum() {
  geo::RollerSpec s;
  s.kind = geo::RollerKind::frustum;
  s.radius_m = 0.12;
  s.small_end_radius_m = 0.08;
  s.length_m = 0.3;
  s.ribs = {8, 0.01, 0.012};
  return s;
}

// The roller on the one-roller rig, its shape frame placed at `origin` with the axis along -y.
mbd::Machine machine_with(const BodyGeometry& body, const dem::Vec3& origin, std::optional<mbd::RigidGround> ground = {}) {
  auto rig = fixtures::one_roller_rig(origin.x(), origin.y(), origin.z() - 0.065, 0.065, 0.1);
  rig.machine.rollers[0].body = body.rigid;
  mbd::WorldSettings world = fixtures::world_with_gravity();
  world.ground = ground;
  return mbd::Machine(rig.machine, world);
}

class RollerMasses : public ::testing::TestWithParam<geo::RollerSpec> {};

TEST_P(RollerMasses, BulletHoldsTheGeometrysMassCentreAndInertia) {
  const geo::RollerSpec spec = GetParam();
  const geo::RollerGeometry g = geo::build_roller(spec, 7850.0);
  const BodyGeometry body = roller_body("roller", spec, 7850.0);
  const dem::Vec3 origin(0.3, 0.2, 0.5);
  const mbd::Machine m = machine_with(body, origin);
  const std::size_t b = mbd::Machine::roller_body(0);
  EXPECT_DOUBLE_EQ(m.bullet_mass_kg(b), g.mass.mass_kg);
  // the rollers' inertia is diagonal in their own axes: Bullet's body axes are the shape axes
  EXPECT_LT((m.bullet_inertia_kg_m2(b) - g.mass.inertia_kg_m2.diagonal()).norm(), 1e-12 * g.mass.inertia_kg_m2.norm());
  EXPECT_LT(m.body_frame(b).shape_in_body.orientation.angularDistance(dem::Quat::Identity()), 1e-15);
  // Bullet's body sits at the geometry's centre of mass (off the origin for a cone or frustum)
  const mbd::Pose shape = m.shape_pose(b);
  EXPECT_LT((shape.position - origin).norm(), 1e-12);
  EXPECT_LT((m.body_state(b).pose.position - shape.apply(g.mass.centre_of_mass_m)).norm(), 1e-12);
  // the DEM wall is the geometry's own shape
  EXPECT_EQ(body.wall_shape.index(), g.wall_shape().index());
}

INSTANTIATE_TEST_SUITE_P(SeedbedRollers, RollerMasses,
                         ::testing::Values(pressure_roller(), cone_roller(), ribbed_frustum()));

TEST(RollerMasses, TheSeedbedRollersWeighTheirClosedForms) {
  const double rho = 7850.0, pi = std::numbers::pi;
  // drum: the 65 mm x 0.6 m cylinder less its cavity, 60 mm x 0.59 m
  const double drum = rho * pi * (0.065 * 0.065 * 0.6 - 0.060 * 0.060 * 0.59);
  EXPECT_NEAR(roller_body("p", pressure_roller(), rho).rigid.mass_kg, drum, 1e-9 * drum);
  // cone: pi r^2 h / 3 with h = r / tan(55 deg)
  const double h = 0.225 / std::tan(55.0 * pi / 180.0);
  const double cone = rho * pi * 0.225 * 0.225 * h / 3.0;
  EXPECT_NEAR(roller_body("c", cone_roller(), rho).rigid.mass_kg, cone, 1e-9 * cone);
}

// Resting on a rigid plane, the roller's axle is at its largest radius above it: an exact cylinder for a
// plain cylinder, the hull of the mesh grown by the chord tolerance for the cone.
TEST(RollerCollision, RollersRestOnAPlaneAtTheirLargestRadius) {
  for (const auto& spec : {pressure_roller(), cone_roller()}) {
    const BodyGeometry body = roller_body("roller", spec, 7850.0);
    mbd::Machine m = machine_with(body, dem::Vec3(0.3, 0.0, spec.radius_m + 0.005), mbd::RigidGround{0.0, 0.5});
    while (m.time_s() < 0.5) m.step();
    EXPECT_NEAR(m.shape_pose(mbd::Machine::roller_body(0)).position.z(), spec.radius_m, 1.5e-3) << spec.radius_m;
    EXPECT_LT(std::abs(m.hitch_velocity_m_s()), 1e-3);
  }
  EXPECT_EQ(roller_body("p", pressure_roller(), 7850.0).rigid.collision.kind, mbd::CollisionShape::Kind::cylinder);
  EXPECT_EQ(roller_body("c", cone_roller(), 7850.0).rigid.collision.kind, mbd::CollisionShape::Kind::convex_hull);
}

TEST(MeshBodies, AnOpenMeshHasNoMass) {
  const geo::RollerGeometry g = geo::build_roller(cone_roller(), 7850.0);
  const BodyGeometry closed = mesh_body("cone", g.surface, 7850.0);
  // the inscribed mesh is a little lighter: about 2.7 tol / r of the cone's volume (docs/geometry.md)
  EXPECT_LT(closed.rigid.mass_kg, g.mass.mass_kg);
  EXPECT_GT(closed.rigid.mass_kg, g.mass.mass_kg * (1 - 2.7 * 0.5e-3 / 0.225 * 1.5));
  std::vector<geo::Triangle> open(g.surface.triangles().begin(), g.surface.triangles().end() - 1);
  const geo::TriangleMesh holed(g.surface.vertices(), open);
  EXPECT_THROW(mesh_body("holed", holed, 7850.0), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::coupling
