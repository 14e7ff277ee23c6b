// The floor's load from the wall contacts of a state: only touching contacts with the scene's own walls count, each
// with the downward part of the particle's force on the wall, where it touches.
#include "coupling/floor_load.h"

#include <gtest/gtest.h>

namespace rollsim::coupling {
namespace {

TEST(FloorLoad, CountsTheTouchingContactsOfTheScenesWallsWhereTheyTouch) {
  dem::State s;
  auto& wc = s.wall_contacts;
  wc.resize_entries(4);
  // two on the floor (wall 0), one on a side wall (wall 1) not touching, one on a roller's wall (wall 2)
  wc.wall = {0, 0, 1, 2};
  wc.touching = {1, 1, 0, 1};
  wc.contact_point = {dem::Vec3(0.1, 0.2, 0), dem::Vec3(0.5, 0.2, 0), dem::Vec3(0, 0.3, 0.1), dem::Vec3(0.1, 0.2, 0.05)};
  wc.force_on_wall = {dem::Vec3(0.3, 0, -2.0), dem::Vec3(0, 0, -5.0), dem::Vec3(0, 0, -7.0), dem::Vec3(0, 0, -11.0)};
  const FloorLoad f = floor_load(s, 2);  // walls 0 and 1 are the scene's, 2 the roller's
  ASSERT_EQ(f.load_N.size(), 2u);
  EXPECT_DOUBLE_EQ(f.within(0.0, 1.0, 0.0, 1.0), 7.0);   // 2 + 5 N, the side wall's idle contact and the roller's out
  EXPECT_DOUBLE_EQ(f.within(0.0, 0.3, 0.1, 0.3), 2.0);   // only the contact at x = 0.1
  EXPECT_DOUBLE_EQ(f.within(0.6, 1.0, 0.0, 1.0), 0.0);
  EXPECT_DOUBLE_EQ(floor_load(s, 3).within(0.0, 1.0, 0.0, 1.0), 18.0);  // with the roller's wall counted as the scene's
}

}  // namespace
}  // namespace rollsim::coupling
