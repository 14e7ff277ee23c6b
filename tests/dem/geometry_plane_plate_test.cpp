// Closest points on the one-sided infinite plane and the double-sided rectangle plate, against values
// worked out by hand.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

#include "dem/geometry/infinite_plane.h"
#include "dem/geometry/rectangle_plate.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // contacts(), expect_*()

TEST(GeometryInfinitePlane, AboveBehindAndOutOfRange) {
  const InfinitePlane floor(Vec3(0, 0, 0.1), Vec3(0, 0, 2));  // normal normalised
  EXPECT_DOUBLE_EQ(floor.normal.z(), 1.0);

  auto above = contacts(floor, Vec3(0.3, -0.2, 0.104), 0.005);
  ASSERT_EQ(above.size(), 1u);
  EXPECT_NEAR(above[0].distance, 0.004, 1e-15);
  expect_vec_near(above[0].point, Vec3(0.3, -0.2, 0.1), 1e-15);
  EXPECT_EQ(above[0].feature, 0);
  expect_consistent(above, Vec3(0.3, -0.2, 0.104));

  // Pushed through: the signed distance is negative and the normal still points out of the half-space.
  auto behind = contacts(floor, Vec3(0, 0, 0.097), 0.005);
  ASSERT_EQ(behind.size(), 1u);
  EXPECT_NEAR(behind[0].distance, -0.003, 1e-15);
  expect_vec_near(behind[0].normal, Vec3::UnitZ(), 0);

  EXPECT_TRUE(contacts(floor, Vec3(0, 0, 0.106), 0.005).empty());
}

TEST(GeometryInfinitePlane, TiltedPlane) {
  // Normal (1, 1, 0)/sqrt(2) through the origin: the point (1, 1, 5) is sqrt(2) in front of it.
  const InfinitePlane wall(Vec3::Zero(), Vec3(1, 1, 0));
  auto r = contacts(wall, Vec3(1, 1, 5), 2.0);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NEAR(r[0].distance, std::sqrt(2.0), 1e-14);
  expect_vec_near(r[0].point, Vec3(0, 0, 5), 1e-14);
}

TEST(GeometryInfinitePlane, BoundsAndValidation) {
  const double inf = std::numeric_limits<double>::infinity();
  const Aabb flat = bounding_box(InfinitePlane(Vec3(1, 2, 3), Vec3::UnitZ()));
  EXPECT_EQ(flat.lower.z(), 3.0);
  EXPECT_EQ(flat.upper.z(), 3.0);
  EXPECT_EQ(flat.lower.x(), -inf);
  const Aabb tilted = bounding_box(InfinitePlane(Vec3::Zero(), Vec3(0, 1, 1)));
  EXPECT_EQ(tilted.lower.z(), -inf);
  EXPECT_EQ(bounding_radius(InfinitePlane()), inf);
  EXPECT_THROW(InfinitePlane(Vec3::Zero(), Vec3::Zero()), std::invalid_argument);
}

// The stacking test's 440 x 400 mm baffle plate, standing in the y-z plane at x = 0.2.
RectanglePlate baffle() { return RectanglePlate(Vec3(0.2, 0, 0.2), Vec3::UnitX(), Vec3::UnitY(), 0.22, 0.20); }

TEST(GeometryRectanglePlate, FaceContactFromBothSides) {
  const RectanglePlate plate = baffle();
  expect_single(contacts(plate, Vec3(0.204, 0.1, 0.3), 0.005), 0, SurfaceRegion::face, 0.004, Vec3(0.2, 0.1, 0.3),
                Vec3::UnitX());

  auto back = contacts(plate, Vec3(0.197, -0.1, 0.1), 0.005);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].distance, 0.003, 1e-15);  // unsigned: a thin plate has two free sides
  expect_vec_near(back[0].normal, -Vec3::UnitX(), 0);
  expect_consistent(back, Vec3(0.197, -0.1, 0.1), 1e-15);
}

TEST(GeometryRectanglePlate, EdgeCornerAndOnThePlate) {
  const RectanglePlate plate = baffle();
  // Beyond the +u edge (y = 0.22) by 3 mm and 4 mm in front: 5 mm to the edge.
  const Vec3 c(0.204, 0.223, 0.25);
  expect_single(contacts(plate, c, 0.006), 0, SurfaceRegion::edge, 0.005, Vec3(0.2, 0.22, 0.25), Vec3(0.8, 0.6, 0),
                1e-14);

  // Beyond the corner (y = -0.22, z = 0.4) by 2, 3 and 6 mm: 7 mm.
  const Vec3 k(0.2 - 0.006, -0.222, 0.403);
  expect_single(contacts(plate, k, 0.01), 0, SurfaceRegion::vertex, 0.007, Vec3(0.2, -0.22, 0.4),
                Vec3(-6, -2, 3) / 7.0, 1e-14);
  EXPECT_TRUE(contacts(plate, k, 0.0069).empty());

  // Exactly in the plate: distance zero, the plate's own normal.
  auto in = contacts(plate, Vec3(0.2, 0, 0.2), 0.001);
  ASSERT_EQ(in.size(), 1u);
  EXPECT_EQ(in[0].distance, 0.0);
  expect_vec_near(in[0].normal, Vec3::UnitX(), 0);
}

TEST(GeometryRectanglePlate, AxesAreOrthonormalisedAndBounded) {
  const RectanglePlate p(Vec3(1, 0, 0), Vec3(0, 0, 3), Vec3(1, 0, 1), 0.5, 0.25);
  expect_vec_near(p.axis_u, Vec3::UnitX(), 1e-15);
  expect_vec_near(p.axis_v, Vec3::UnitY(), 1e-15);
  const Aabb b = bounding_box(p);
  expect_vec_near(b.lower, Vec3(0.5, -0.25, 0), 1e-15);
  expect_vec_near(b.upper, Vec3(1.5, 0.25, 0), 1e-15);
  EXPECT_NEAR(bounding_radius(p), std::hypot(1.5, 0.25), 1e-15);
  EXPECT_THROW(RectanglePlate(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitZ(), 1, 1), std::invalid_argument);
  EXPECT_THROW(RectanglePlate(Vec3::Zero(), Vec3::UnitZ(), Vec3::UnitX(), 0, 1), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::dem::geometry
