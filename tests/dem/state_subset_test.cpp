// A part of a state: bonds between kept particles go with their carried forces, clumps go whole or not at
// all, and whole bodies are what a caller keeps with with_whole_bodies.
#include "dem/state_subset.h"

#include <gtest/gtest.h>

using namespace rollsim::dem;

namespace {

State four_in_a_row() {
  State s;
  for (int k = 0; k < 4; ++k) s.particles.add(10 + k, Vec3(0.01 * k, 0, 0), 0.005, 2680.0, 0, k < 2 ? 0 : 1);
  s.bonds.add(0, 1);
  s.bonds.add(1, 2);
  s.bonds.add(2, 3);
  s.bonds.normal_force = {1.0, 2.0, 3.0};
  s.bonds.formed = true;
  s.bonds.index(4);
  return s;
}

}  // namespace

TEST(StateSubset, BondsBetweenKeptParticlesGoWithTheirForces) {
  const State s = four_in_a_row();
  const State t = state_subset(s, {0, 1, 3});
  ASSERT_EQ(t.particles.size(), 3u);
  EXPECT_EQ(t.particles.id[2], 13);
  ASSERT_EQ(t.bonds.size(), 1u);  // only 0-1: 1-2 and 2-3 lost their particle 2
  EXPECT_EQ(t.bonds.i[0], 0);
  EXPECT_EQ(t.bonds.j[0], 1);
  EXPECT_EQ(t.bonds.normal_force[0], 1.0);
  EXPECT_TRUE(t.bonds.formed);
  EXPECT_EQ(t.bonds.row_start.size(), 4u);
}

TEST(StateSubset, WholeBodiesAndClumps) {
  State s = four_in_a_row();
  EXPECT_EQ(with_whole_bodies(s.particles, {3}), (std::vector<ParticleIndex>{2, 3}));  // body 1 is 2 and 3
  s.clumps.make(s.particles, {2, 3});
  const State t = state_subset(s, {2, 3});
  ASSERT_EQ(t.clumps.size(), 1u);
  EXPECT_EQ(t.clumps.member[0], 0);
  EXPECT_EQ(t.clumps.member[1], 1);
  EXPECT_EQ(t.particles.clump[0], 0);
  EXPECT_NEAR(t.clumps.mass[0], s.clumps.mass[0], 0.0);
  EXPECT_THROW(state_subset(s, {0, 1, 3}), std::invalid_argument);  // the clump 2-3 would be cut
  EXPECT_THROW(state_subset(s, {1, 0}), std::invalid_argument);
}

// The contacts go with the part: a pair between two kept particles keeps its history (the tangential spring) and
// its touching flag under the new indices, a pair with a dropped particle goes, and a kept particle's wall contact
// keeps its wall index and history.
TEST(StateSubset, ContactsBetweenKeptParticlesAndWallContactsGoWithTheirHistories) {
  State s = four_in_a_row();
  PairList& pl = s.pairs;
  pl.row_start = {0, 1, 3, 3, 3};  // pairs 0-1, 1-2, 1-3
  pl.resize_pairs(3);
  pl.partner = {1, 2, 3};
  for (int e = 0; e < 3; ++e) {
    pl.history.tangential(static_cast<size_t>(e)) = Vec3(e + 1.0, 0, 0);
    pl.touching[static_cast<size_t>(e)] = 1;
  }
  pl.build_columns(4);
  WallContactList& wc = s.wall_contacts;
  wc.row_start = {0, 0, 0, 0, 1};  // particle 3 touches wall 2
  wc.resize_entries(1);
  wc.wall[0] = 2;
  wc.history[0].tangential_displacement = Vec3(0, 7.0, 0);
  wc.touching[0] = 1;
  const State t = state_subset(s, {0, 1, 3});
  ASSERT_EQ(t.pairs.row_start, (std::vector<std::int32_t>{0, 1, 2, 2}));
  ASSERT_EQ(t.pairs.partner, (std::vector<ParticleIndex>{1, 2}));  // 0-1, and 1-3 as 1-2; 1-2 went with particle 2
  EXPECT_EQ(t.pairs.history.get(1).tangential_displacement.x(), 3.0);
  EXPECT_EQ(t.pairs.touching[1], 1);
  EXPECT_EQ(t.pairs.col_start.size(), 4u);
  ASSERT_EQ(t.wall_contacts.row_start, (std::vector<std::int32_t>{0, 0, 0, 1}));
  EXPECT_EQ(t.wall_contacts.wall[0], 2);
  EXPECT_EQ(t.wall_contacts.history[0].tangential_displacement.y(), 7.0);
}

// A machine's pass appends its rollers' walls after the scene's: the bed it leaves keeps its contacts with the
// scene's walls (with their histories) and loses those with the rollers, so it fits the scene's model.
TEST(StateSubset, KeepFirstWallsDropsTheLaterWallsAndTheirContacts) {
  State s = four_in_a_row();
  s.walls.resize(4);
  WallContactList& wc = s.wall_contacts;
  wc.row_start = {0, 2, 2, 3, 4};  // particle 0: walls 0 and 3; particle 2: wall 2; particle 3: wall 1
  wc.resize_entries(4);
  wc.wall = {0, 3, 2, 1};
  for (int e = 0; e < 4; ++e) {
    wc.history[static_cast<size_t>(e)].tangential_displacement = Vec3(e + 1.0, 0, 0);
    wc.touching[static_cast<size_t>(e)] = 1;
  }
  keep_first_walls(s, 2);
  EXPECT_EQ(s.walls.size(), 2u);
  ASSERT_EQ(s.wall_contacts.row_start, (std::vector<std::int32_t>{0, 1, 1, 1, 2}));
  ASSERT_EQ(s.wall_contacts.wall, (std::vector<std::int32_t>{0, 1}));
  EXPECT_EQ(s.wall_contacts.history[0].tangential_displacement.x(), 1.0);
  EXPECT_EQ(s.wall_contacts.history[1].tangential_displacement.x(), 4.0);
  EXPECT_EQ(s.wall_contacts.touching.size(), 2u);
  EXPECT_EQ(s.wall_contacts.force_on_wall.size(), 2u);
  EXPECT_EQ(s.bonds.size(), 3u);  // the bonds stay
}
