// The box container: inner corners give one contact per face, outer edges and corners exactly one.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

#include "dem/geometry/box.h"
#include "geometry_test_support.h"

namespace rollsim::dem::geometry {
namespace {

using namespace test;  // contacts(), expect_*()

// The stacking test's 400 x 350 x 400 mm box.
const Vec3 kHalf(0.2, 0.175, 0.2);

TEST(GeometryBox, SphereInACornerTouchesThreeFaces) {
  const Box box(kHalf);
  const Vec3 c(-0.197, 0.171, -0.198);  // 3, 4 and 2 mm from the -x, +y and -z faces
  auto r = contacts(box, c, 0.005);
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(r[0].feature, box_minus_x);
  EXPECT_EQ(r[1].feature, box_plus_y);
  EXPECT_EQ(r[2].feature, box_minus_z);
  EXPECT_NEAR(r[0].distance, 0.003, 1e-15);
  EXPECT_NEAR(r[1].distance, 0.004, 1e-15);
  EXPECT_NEAR(r[2].distance, 0.002, 1e-15);
  expect_vec_near(r[0].normal, Vec3::UnitX(), 0);   // inward
  expect_vec_near(r[1].normal, -Vec3::UnitY(), 0);
  expect_vec_near(r[2].normal, Vec3::UnitZ(), 0);
  expect_vec_near(r[1].point, Vec3(-0.197, 0.175, -0.198), 1e-15);
  for (const auto& p : r) EXPECT_EQ(p.region, SurfaceRegion::face);
  expect_consistent(r, c, 1e-15);
}

TEST(GeometryBox, OpenTopHasFiveFaces) {
  const Box box = Box::open_top(kHalf);
  const Vec3 c(0.198, 0, 0.199);  // near the +x wall and the missing lid
  auto r = contacts(box, c, 0.005);
  ASSERT_EQ(r.size(), 1u);
  EXPECT_EQ(r[0].feature, box_plus_x);
  // Above the open top, outside the rim of the +x wall: the wall's free edge.
  expect_single(contacts(box, Vec3(0.203, 0, 0.204), 0.006), box_plus_x, SurfaceRegion::edge, 0.005,
                Vec3(0.2, 0, 0.2), Vec3(0.6, 0, 0.8), 1e-14);
}

TEST(GeometryBox, OuterEdgeAndCornerAreOneContact) {
  const Box box(kHalf);
  const Vec3 e(0.203, 0.0, 0.204);  // beyond the +x/+z edge: 5 mm from it
  auto edge = contacts(box, e, 0.006);
  ASSERT_EQ(edge.size(), 1u);
  EXPECT_EQ(edge[0].feature, box_plus_x);  // the lower of the two face ids owns the edge
  EXPECT_EQ(edge[0].region, SurfaceRegion::edge);
  EXPECT_NEAR(edge[0].distance, 0.005, 1e-15);
  expect_consistent(edge, e, 1e-15);
  // Without deduplication both faces are candidates.
  EXPECT_EQ(contacts(box, e, 0.006, false).size(), 2u);

  const Vec3 k(-0.202, -0.178, 0.206);  // beyond the -x/-y/+z corner by 2, 3, 6 mm: 7 mm
  expect_single(contacts(box, k, 0.008), box_minus_x, SurfaceRegion::vertex, 0.007, Vec3(-0.2, -0.175, 0.2),
                Vec3(-2, -3, 6) / 7.0, 1e-14);
}

TEST(GeometryBox, BesideTheOuterWallOnlyThatWallPushes) {
  // A particle that spilled out and lies against the outside of the +x wall, 1 mm below its top edge:
  // the wall pushes it outwards; the lid's edge contact is not a second, spurious one.
  const Box box(kHalf);
  const Vec3 c(0.204, 0.0, 0.199);
  expect_single(contacts(box, c, 0.006), box_plus_x, SurfaceRegion::face, 0.004, Vec3(0.2, 0, 0.199), Vec3::UnitX());
  EXPECT_EQ(contacts(box, c, 0.006, false).size(), 2u);  // the lid is still a candidate
}

TEST(GeometryBox, DeduplicatedContactsAreCandidatesAndNoNearerPointIsMissed) {
  // Over random centres near the box: every deduplicated contact's feature is among the candidates, and
  // the nearest candidate distance is always reported (no contact is lost by the deduplication).
  const Box box(kHalf, {true, false, true, true, true, false});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.23, 0.23);
  for (int i = 0; i < 2000; ++i) {
    const Vec3 c(u(rng), u(rng), u(rng));
    auto dedup = contacts(box, c, 0.02, true);
    auto all = contacts(box, c, 0.02, false);
    for (const auto& p : dedup)
      EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const SurfacePoint& q) { return q.feature == p.feature; }));
    if (!all.empty()) {
      ASSERT_FALSE(dedup.empty());
      double nearest_all = 1e9, nearest_dedup = 1e9;
      for (const auto& q : all) nearest_all = std::min(nearest_all, q.distance);
      for (const auto& q : dedup) nearest_dedup = std::min(nearest_dedup, q.distance);
      EXPECT_DOUBLE_EQ(nearest_all, nearest_dedup);
    }
    expect_consistent(dedup, c, 1e-14);
  }
}

TEST(GeometryBox, BoundsAndValidation) {
  const Box box(kHalf);
  expect_vec_near(bounding_box(box).upper, kHalf, 0);
  EXPECT_NEAR(bounding_radius(box), kHalf.norm(), 1e-15);
  EXPECT_THROW(Box(Vec3(0.1, 0, 0.1)), std::invalid_argument);
  EXPECT_THROW(Box(kHalf, {false, false, false, false, false, false}), std::invalid_argument);
}

}  // namespace
}  // namespace rollsim::dem::geometry
