// A wall's frame transforms (dem/wall.h): an unrotated wall takes the shortcut that skips the rotation and gives
// the values of the full rotation; a wall turned by any angle, however small, still rotates.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/wall.h"

using namespace rollsim::dem;

namespace {

TEST(WallState, UnrotatedShortcutGivesTheRotatedValues) {
  WallState s;
  s.position = Vec3(0.1, -0.2, 0.3);
  ASSERT_TRUE(s.unrotated());
  const Vec3 x(0.37, 1.25, -0.5), d(0.6, 0.0, -0.8);
  const Quat q = Quat::Identity();
  EXPECT_EQ(s.to_local(x), Vec3(q.conjugate() * (x - s.position)));
  EXPECT_EQ(s.to_world_direction(d), Vec3(q * d));
  EXPECT_EQ(s.to_world_point(x), Vec3(q * x + s.position));
}

TEST(WallState, ATurnedWallRotates) {
  WallState s;
  s.position = Vec3(0.1, -0.2, 0.3);
  for (const double angle : {M_PI / 2, 1e-12}) {
    s.orientation = Quat(Eigen::AngleAxisd(angle, Vec3::UnitZ()));
    EXPECT_FALSE(s.unrotated()) << angle;
    const Vec3 x(1.1, -0.2, 0.3);  // 1 m along x from the origin of the frame
    const Vec3 local = s.to_local(x);
    EXPECT_NEAR(local.x(), std::cos(angle), 1e-15) << angle;
    EXPECT_NEAR(local.y(), -std::sin(angle), 1e-15) << angle;
    EXPECT_NEAR((s.to_world_point(local) - x).norm(), 0.0, 1e-15) << angle;
    EXPECT_NEAR(s.to_world_direction(Vec3::UnitX()).y(), std::sin(angle), 1e-15) << angle;
  }
}

}  // namespace
