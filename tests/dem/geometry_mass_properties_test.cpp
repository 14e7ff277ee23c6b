// Mass properties: closed forms against textbook values, the mesh integrals against exact polyhedra
// and, on fine meshes of a cylinder, a frustum and a cone, against the closed forms within 0.5 %.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "dem/geometry/mass_properties.h"
#include "dem/geometry/shape_tessellation.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // expect_vec_near()

constexpr double kPi = std::numbers::pi;
constexpr double kSteel = 7850.0;  // kg/m^3

TEST(GeometryMassProperties, UnitCubeAndItsTranslate) {
  const TriangleMesh cube = tessellate(Box(Vec3::Constant(0.5)));
  const MassProperties m = mesh_mass_properties(cube, 1000.0);
  EXPECT_NEAR(m.volume_m3, 1.0, 1e-14);
  EXPECT_NEAR(m.mass_kg, 1000.0, 1e-11);
  expect_vec_near(m.centre_of_mass_m, Vec3::Zero(), 1e-15);
  EXPECT_LE((m.inertia_kg_m2 - Mat3::Identity() * 1000.0 / 6.0).norm(), 1e-10);
  // Far from the origin: the centroid moves, the inertia about it does not (no cancellation).
  std::vector<Vec3> shifted = cube.vertices();
  for (Vec3& v : shifted) v += Vec3(250.0, -40.0, 12.5);
  const MassProperties s = mesh_mass_properties(TriangleMesh(shifted, cube.triangles()), 1000.0);
  expect_vec_near(s.centre_of_mass_m, Vec3(250.0, -40.0, 12.5), 1e-12);
  EXPECT_LE((s.inertia_kg_m2 - m.inertia_kg_m2).norm(), 1e-9);
}

TEST(GeometryMassProperties, RightTetrahedronExact) {
  // Unit right tetrahedron, density 1: V = 1/6, centroid (1/4, 1/4, 1/4); about the centroid
  // Ixx = 1/30 - V (2/16) = 1/80 and Ixy = -(1/120 - V/16) = 1/480.
  const TriangleMesh tet({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {0, 3, 2}});
  const MassProperties m = mesh_mass_properties(tet, 1.0);
  EXPECT_NEAR(m.volume_m3, 1.0 / 6.0, 1e-15);
  expect_vec_near(m.centre_of_mass_m, Vec3::Constant(0.25), 1e-15);
  Mat3 expected;
  expected << 1.0 / 80, 1.0 / 480, 1.0 / 480, 1.0 / 480, 1.0 / 80, 1.0 / 480, 1.0 / 480, 1.0 / 480, 1.0 / 80;
  EXPECT_LE((m.inertia_kg_m2 - expected).norm(), 1e-15);
  // Turned inside out it is the same body.
  const TriangleMesh inward(tet.vertices(), {{0, 1, 2}, {0, 3, 1}, {1, 3, 2}, {0, 2, 3}});
  EXPECT_NEAR(mesh_mass_properties(inward, 1.0).volume_m3, 1.0 / 6.0, 1e-15);
}

TEST(GeometryMassProperties, ClosedFormsAgainstTextbookFormulas) {
  // Cone of base radius r and height h: centroid h/4 above the base, Izz = 3/10 m r^2,
  // Ixx about the centroid = 3/20 m r^2 + 3/80 m h^2.
  const double r = 0.225, h = 0.4;
  const MassProperties cone = solid_frustum_mass_properties(r, 0.0, 0.0, h, kSteel);
  const double m = kSteel * kPi * r * r * h / 3.0;
  EXPECT_NEAR(cone.mass_kg, m, 1e-12 * m);
  EXPECT_NEAR(cone.centre_of_mass_m.z(), h / 4.0, 1e-15);
  EXPECT_NEAR(cone.inertia_kg_m2(2, 2), 0.3 * m * r * r, 1e-12);
  EXPECT_NEAR(cone.inertia_kg_m2(0, 0), 0.15 * m * r * r + 3.0 / 80.0 * m * h * h, 1e-12);
  // The same cone with its apex at the bottom: centroid 3h/4 up.
  EXPECT_NEAR(solid_frustum_mass_properties(0.0, 0.0, r, h, kSteel).centre_of_mass_m.z(), 0.75 * h, 1e-15);
  // Frustum centroid: h (r0^2 + 2 r0 r1 + 3 r1^2) / (4 (r0^2 + r0 r1 + r1^2)) from the r0 end.
  const double r0 = 0.225, r1 = 0.1;
  const MassProperties fr = solid_frustum_mass_properties(r0, -0.1, r1, 0.1, kSteel);
  EXPECT_NEAR(fr.centre_of_mass_m.z() + 0.1, 0.2 * (r0 * r0 + 2 * r0 * r1 + 3 * r1 * r1) / (4 * (r0 * r0 + r0 * r1 + r1 * r1)), 1e-15);
  // Cylinder: m r^2 / 2 and m (3 r^2 + L^2) / 12.
  const MassProperties cyl = solid_cylinder_mass_properties(0.065, 0.6, kSteel);
  const double mc = kSteel * kPi * 0.065 * 0.065 * 0.6;
  EXPECT_NEAR(cyl.mass_kg, mc, 1e-12 * mc);
  EXPECT_NEAR(cyl.inertia_kg_m2(2, 2), 0.5 * mc * 0.065 * 0.065, 1e-14);
  EXPECT_NEAR(cyl.inertia_kg_m2(1, 1), mc * (3 * 0.065 * 0.065 + 0.36) / 12.0, 1e-12);
  // A tube is a cylinder with a cylinder removed.
  const MassProperties tube = hollow_cylinder_mass_properties(0.065, 0.06, 0.6, kSteel);
  const MassProperties diff = remove(cyl, solid_cylinder_mass_properties(0.06, 0.6, kSteel));
  EXPECT_NEAR(tube.mass_kg, diff.mass_kg, 1e-11);
  EXPECT_LE((tube.inertia_kg_m2 - diff.inertia_kg_m2).norm(), 1e-12);
}

TEST(GeometryMassProperties, PrincipalAxesOfATiltedBody) {
  // A 2 x 1 x 0.5 block turned 30 degrees about z: principal moments m/12 (b^2 + c^2) ascending, and the
  // axes turn back onto the block's edges.
  const Eigen::AngleAxisd turn(std::numbers::pi / 6, Vec3::UnitZ());
  std::vector<Vec3> v = tessellate(Box(Vec3(1, 0.5, 0.25))).vertices();
  for (Vec3& p : v) p = turn * p;
  const MassProperties m = mesh_mass_properties(TriangleMesh(v, tessellate(Box(Vec3(1, 0.5, 0.25))).triangles()), 1.0);
  EXPECT_GT(std::abs(m.inertia_kg_m2(0, 1)), 0.01);
  const double mass = 1.0;  // 2 x 1 x 0.5 m^3 at 1 kg/m^3
  expect_vec_near(m.principal_moments(), Vec3(mass / 12 * (1 + 0.25), mass / 12 * (4 + 0.25), mass / 12 * (4 + 1)), 1e-14);
  const Mat3 axes = m.principal_axes();
  EXPECT_NEAR(std::abs(axes.col(0).dot(turn * Vec3::UnitX())), 1.0, 1e-12);  // least moment: the long axis
  EXPECT_NEAR(axes.determinant(), 1.0, 1e-12);
}

TEST(GeometryMassProperties, CombineIsTheParallelAxisTheorem) {
  // Two unit cubes side by side are a 2 x 1 x 1 block.
  const MassProperties cube = mesh_mass_properties(tessellate(Box(Vec3::Constant(0.5))), 1.0);
  MassProperties left = cube, right = cube;
  left.centre_of_mass_m = Vec3(-0.5, 0, 0);
  right.centre_of_mass_m = Vec3(0.5, 0, 0);
  const MassProperties block = combine(left, right);
  const MassProperties expected = mesh_mass_properties(tessellate(Box(Vec3(1, 0.5, 0.5))), 1.0);
  EXPECT_NEAR(block.mass_kg, 2.0, 1e-14);
  EXPECT_LE((block.inertia_kg_m2 - expected.inertia_kg_m2).norm(), 1e-14);
  EXPECT_LE((remove(block, right).inertia_kg_m2 - cube.inertia_kg_m2).norm(), 1e-14);
  expect_vec_near(remove(block, right).centre_of_mass_m, left.centre_of_mass_m, 1e-15);
}

double relative_error(double mesh, double exact) { return std::abs(mesh - exact) / std::abs(exact); }

// A fine mesh's mass, centroid and inertia within 0.5 % of the closed form.
void expect_mesh_matches(const char* what, const TriangleMesh& mesh, const MassProperties& exact) {
  ASSERT_TRUE(mesh.is_closed());
  const MassProperties m = mesh_mass_properties(mesh, kSteel);
  const double e_mass = relative_error(m.mass_kg, exact.mass_kg);
  const double e_axial = relative_error(m.inertia_kg_m2(2, 2), exact.inertia_kg_m2(2, 2));
  const double e_transverse = relative_error(m.inertia_kg_m2(0, 0), exact.inertia_kg_m2(0, 0));
  std::printf("%s, %d triangles: mass %.3f%%, Izz %.3f%%, Ixx %.3f%% below the closed form\n", what,
              mesh.triangle_count(), 100 * e_mass, 100 * e_axial, 100 * e_transverse);
  EXPECT_LT(e_mass, 0.005);
  for (int a = 0; a < 3; ++a) EXPECT_LT(relative_error(m.inertia_kg_m2(a, a), exact.inertia_kg_m2(a, a)), 0.005);
  EXPECT_NEAR(m.centre_of_mass_m.z(), exact.centre_of_mass_m.z(), 0.005 * exact.centre_of_mass_m.norm() + 1e-12);
  EXPECT_LT(std::abs(m.inertia_kg_m2(0, 1)), 1e-9 * m.inertia_kg_m2(0, 0));
  // The inscribed mesh is slightly smaller than the true body.
  EXPECT_LT(m.mass_kg, exact.mass_kg);
}

TEST(GeometryMassProperties, FineMeshesMatchClosedForms) {
  // Pressure roller (130 mm), a frustum and the forming cone (450 mm, half-angle 55 deg), 0.05 mm chords.
  // An inscribed polygon loses about 1.3 tol / r of the area and twice that of the polar moment.
  const double tol = 0.05e-3;
  expect_mesh_matches("cylinder r 65 mm", tessellate(Cylinder::solid(0.065, 0.6), tol),
                      solid_cylinder_mass_properties(0.065, 0.6, kSteel));
  expect_mesh_matches("frustum r 225/100 mm", tessellate(Frustum::solid(0.225, -0.08, 0.1, 0.08), tol),
                      solid_frustum_mass_properties(0.225, -0.08, 0.1, 0.08, kSteel));
  const double h = 0.225 / std::tan(55.0 * kPi / 180.0);
  expect_mesh_matches("cone r 225 mm", tessellate(Frustum::solid(0.225, 0.0, 0.0, h), tol),
                      solid_frustum_mass_properties(0.225, 0.0, 0.0, h, kSteel));
}

TEST(GeometryMassProperties, Errors) {
  EXPECT_THROW(mesh_mass_properties(tessellate(Box::open_top(Vec3::Constant(1))), 1.0), std::invalid_argument);
  EXPECT_THROW(mesh_mass_properties(tessellate(Box(Vec3::Constant(1))), 0.0), std::invalid_argument);
  EXPECT_THROW(hollow_cylinder_mass_properties(0.05, 0.06, 1.0, kSteel), std::invalid_argument);
  EXPECT_THROW(solid_frustum_mass_properties(0.0, 0.0, 0.0, 1.0, kSteel), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::dem::geometry
