// Cylinders and frustums/cones, solid and thin shell: closest points against hand-computed values,
// inside, outside, on the axis, at rims and at the apex.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>

#include "dem/geometry/cylinder.h"
#include "dem/geometry/frustum.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // contacts(), expect_*()

// The seedbed finisher's pressure roller: 130 mm diameter (0.6 m long, an assumed working width).
const Cylinder kPressureRoller = Cylinder::solid(0.065, 0.6);

TEST(GeometrySolidCylinder, OutsideRadially) {
  const Vec3 c(0.042, 0.056, 0.1);  // rho = 70 mm, 5 mm outside
  expect_single(contacts(kPressureRoller, c, 0.006), axisymmetric_lateral, SurfaceRegion::face, 0.005,
                Vec3(0.039, 0.052, 0.1), Vec3(0.6, 0.8, 0));
  EXPECT_TRUE(contacts(kPressureRoller, c, 0.0049).empty());
}

TEST(GeometrySolidCylinder, InsideIsPushedOutThroughTheNearestFace) {
  // 2 mm inside the lateral surface, far from the ends: signed distance -2 mm, outward normal.
  expect_single(contacts(kPressureRoller, Vec3(0, -0.063, 0.0), 0.005), axisymmetric_lateral, SurfaceRegion::face,
                -0.002, Vec3(0, -0.065, 0), -Vec3::UnitY());
  // 1 mm inside the +z end disc, 10 mm from the lateral surface: the disc is nearer.
  auto disc = contacts(kPressureRoller, Vec3(0.055, 0, 0.299), 0.005);
  ASSERT_EQ(disc.size(), 1u);
  EXPECT_EQ(disc[0].feature, axisymmetric_disc_z1);
  EXPECT_NEAR(disc[0].distance, -0.001, 1e-15);
  expect_vec_near(disc[0].normal, Vec3::UnitZ(), 0);
  expect_consistent(disc, Vec3(0.055, 0, 0.299), 1e-15);
  // On the axis in the middle: the lateral surface (65 mm) is nearer than the ends (300 mm); by
  // convention the contact lies in the local +x direction.
  auto axis = contacts(kPressureRoller, Vec3(0, 0, 0.01), 0.005);
  ASSERT_EQ(axis.size(), 1u);
  EXPECT_NEAR(axis[0].distance, -0.065, 1e-15);
  expect_vec_near(axis[0].point, Vec3(0.065, 0, 0.01), 1e-15);
}

TEST(GeometrySolidCylinder, EndDiscRimAndAxis) {
  auto end = contacts(kPressureRoller, Vec3(0.01, 0.02, -0.303), 0.005);
  ASSERT_EQ(end.size(), 1u);
  EXPECT_EQ(end[0].feature, axisymmetric_disc_z0);
  EXPECT_NEAR(end[0].distance, 0.003, 1e-15);
  expect_vec_near(end[0].normal, -Vec3::UnitZ(), 0);
  // Beyond the rim by 3 mm radially and 4 mm axially: 5 mm from the rim, owned by the lateral surface.
  expect_single(contacts(kPressureRoller, Vec3(0, 0.068, 0.304), 0.006), axisymmetric_lateral, SurfaceRegion::edge,
                0.005, Vec3(0, 0.065, 0.3), Vec3(0, 0.6, 0.8));
  // On the axis beyond the end: the disc centre.
  auto axis = contacts(kPressureRoller, Vec3(0, 0, 0.302), 0.005);
  ASSERT_EQ(axis.size(), 1u);
  expect_vec_near(axis[0].point, Vec3(0, 0, 0.3), 0);
  EXPECT_EQ(axis[0].region, SurfaceRegion::face);
}

TEST(GeometryShellCylinder, ContainerFromInsideAndOutside) {
  const Cylinder drum = Cylinder::shell(0.2, 0.4, /*disc_at_minus_z=*/true, /*disc_at_plus_z=*/false);
  // Inside next to the wall: unsigned distance, normal pointing inwards (towards the centre).
  auto in = contacts(drum, Vec3(0.197, 0, 0), 0.005);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_NEAR(in[0].distance, 0.003, 1e-15);
  expect_vec_near(in[0].normal, -Vec3::UnitX(), 1e-15);
  // Outside next to the wall: pushed outwards, not sucked in.
  auto out = contacts(drum, Vec3(0, 0.204, 0), 0.005);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_NEAR(out[0].distance, 0.004, 1e-15);
  expect_vec_near(out[0].normal, Vec3::UnitY(), 1e-15);
  // Inside the bottom corner: the wall and the floor disc, one contact each.
  const Vec3 corner(0.0, -0.198, -0.197);
  auto both = contacts(drum, corner, 0.005);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].feature, axisymmetric_lateral);
  EXPECT_EQ(both[1].feature, axisymmetric_disc_z0);
  EXPECT_NEAR(both[0].distance, 0.002, 1e-15);
  EXPECT_NEAR(both[1].distance, 0.003, 1e-15);
  expect_consistent(both, corner, 1e-15);
  // Inside the open top corner: only the wall.
  EXPECT_EQ(contacts(drum, Vec3(0.0, -0.198, 0.197), 0.005).size(), 1u);
  // Outside beyond the bottom rim: one rim contact.
  auto rim = contacts(drum, Vec3(0.203, 0, -0.204), 0.006);
  ASSERT_EQ(rim.size(), 1u);
  EXPECT_EQ(rim[0].region, SurfaceRegion::edge);
  EXPECT_NEAR(rim[0].distance, 0.005, 1e-15);
  EXPECT_EQ(contacts(drum, Vec3(0.203, 0, -0.204), 0.006, false).size(), 2u);
  // Below the floor, inside the rim's radius: the floor only, even though the rim is within range too.
  auto below = contacts(drum, Vec3(0.199, 0, -0.202), 0.005);
  ASSERT_EQ(below.size(), 1u);
  EXPECT_EQ(below[0].feature, axisymmetric_disc_z0);
  EXPECT_NEAR(below[0].distance, 0.002, 1e-15);
  // Above the open top's rim: the rim, a free edge.
  auto top = contacts(drum, Vec3(0.196, 0, 0.203), 0.006);
  ASSERT_EQ(top.size(), 1u);
  EXPECT_EQ(top[0].region, SurfaceRegion::edge);
  EXPECT_NEAR(top[0].distance, 0.005, 1e-15);
}

// A 45 degree cone: radius 1 at z = 0, apex at z = 1.
const Frustum kCone = Frustum::solid(1.0, 0.0, 0.0, 1.0);

TEST(GeometrySolidCone, LateralApexBaseAndAxis) {
  EXPECT_NEAR(kCone.half_angle_rad(), std::numbers::pi / 4, 1e-15);
  // (rho, z) = (1, 1): outward normal (1, 1)/sqrt(2), foot (0.5, 0.5), distance 1/sqrt(2).
  expect_single(contacts(kCone, Vec3(0, 1, 1), 1.0), axisymmetric_lateral, SurfaceRegion::face, std::sqrt(0.5),
                Vec3(0, 0.5, 0.5), Vec3(0, 1, 1).normalized());
  // Above the apex on the axis: the apex, region vertex.
  expect_single(contacts(kCone, Vec3(0, 0, 1.01), 0.02), axisymmetric_lateral, SurfaceRegion::vertex, 0.01,
                Vec3(0, 0, 1), Vec3::UnitZ());
  // Inside on the axis at z = 0.2: the base (0.2) is nearer than the lateral (0.8 / sqrt 2 = 0.566).
  auto in = contacts(kCone, Vec3(0, 0, 0.2), 0.01);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].feature, axisymmetric_disc_z0);
  EXPECT_NEAR(in[0].distance, -0.2, 1e-15);
  // Inside on the axis at z = 0.6: the lateral (0.4 / sqrt 2 = 0.283) is nearer, taken along +x.
  auto up = contacts(kCone, Vec3(0, 0, 0.6), 0.01);
  ASSERT_EQ(up.size(), 1u);
  EXPECT_EQ(up[0].feature, axisymmetric_lateral);
  EXPECT_NEAR(up[0].distance, -0.4 / std::sqrt(2.0), 1e-15);
  expect_vec_near(up[0].point, Vec3(0.2, 0, 0.8), 1e-15);
  // Below the base rim: the rim.
  expect_single(contacts(kCone, Vec3(-1.03, 0, -0.04), 0.06), axisymmetric_lateral, SurfaceRegion::edge, 0.05,
                Vec3(-1, 0, 0), Vec3(-0.6, 0, -0.8));
}

TEST(GeometryShellFrustum, HopperFromBothSides) {
  // A hopper widening upwards: radius 0.1 at z = 0 to 0.3 at z = 0.2, with a floor disc.
  const Frustum hopper = Frustum::shell(0.1, 0.0, 0.3, 0.2, true, false);
  const double s = std::sqrt(0.5);  // 45 degrees: lateral normal (outward) is (s, -s) in (rho, z)
  // Inside, 3 mm from the wall along its normal from the wall point (rho, z) = (0.2, 0.1).
  const Vec3 in(0.2 - 0.003 * s, 0, 0.1 + 0.003 * s);
  auto r = contacts(hopper, in, 0.005);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].distance, 0.003, 1e-15);
  expect_vec_near(r[0].point, Vec3(0.2, 0, 0.1), 1e-15);
  expect_vec_near(r[0].normal, Vec3(-s, 0, s), 1e-15);
  EXPECT_THROW(Frustum::shell(0.1, 0, 0.0, 0.2, false, true), std::invalid_argument);
  EXPECT_THROW(Frustum::solid(0.0, 0, 0.0, 0.2), std::invalid_argument);
  EXPECT_THROW(Frustum::solid(0.1, 0.2, 0.1, 0.2), std::invalid_argument);
}

TEST(GeometryAxisymmetric, RandomQueriesAreConsistentAndSolidHasOneContact) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.35, 0.35);
  const Frustum frustum = Frustum::solid(0.225, -0.08, 0.05, 0.08);
  const Frustum hopper = Frustum::shell(0.225, -0.08, 0.05, 0.08, true, true);
  for (int i = 0; i < 3000; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    auto solid = contacts(frustum, c, 0.05);
    EXPECT_LE(solid.size(), 1u);
    expect_consistent(solid, c, 1e-14);
    auto shell = contacts(hopper, c, 0.05);
    expect_consistent(shell, c, 1e-14);
    auto all = contacts(hopper, c, 0.05, false);
    EXPECT_GE(all.size(), shell.size());
    for (const auto& p : shell) EXPECT_GE(p.distance, 0.0);
  }
}

TEST(GeometryAxisymmetric, Bounds) {
  EXPECT_NEAR(bounding_radius(kPressureRoller), std::hypot(0.065, 0.3), 1e-15);
  expect_vec_near(bounding_box(kCone).lower, Vec3(-1, -1, 0), 0);
  EXPECT_NEAR(bounding_radius(kCone), 1.0, 1e-15);
  EXPECT_THROW(Cylinder::solid(0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::dem::geometry
