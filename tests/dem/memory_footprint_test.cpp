// The bytes a state's arrays hold, by part: each part the sum of its arrays' capacities times their element sizes,
// and the parts a state does not use (no bonds, no clumps) zero.
#include "dem/memory_footprint.h"

#include <gtest/gtest.h>

namespace rollsim::dem {
namespace {

TEST(MemoryFootprint, EachPartIsTheCapacityOfItsArrays) {
  State s;
  s.particles.reserve(100);
  for (int k = 0; k < 10; ++k) s.particles.add(k, Vec3(0.01 * k, 0, 0), 0.005, 2680.0, 0);
  const MemoryFootprint empty = memory_footprint(s);
  // 100 reserved: five Vec3 (120 B), four doubles (32 B), id (8 B), material, body, clump (12 B)
  EXPECT_EQ(empty.particles, 100u * (5 * sizeof(Vec3) + 5 * sizeof(double) + sizeof(ParticleId) + 3 * sizeof(std::int32_t)));
  EXPECT_EQ(empty.bonds, 0u);
  EXPECT_LE(empty.clumps, sizeof(std::int32_t));  // the members' row start {0}
  EXPECT_EQ(empty.pairs, 0u);

  s.bonds.add(0, 1);
  s.bonds.add(1, 2);
  s.bonds.i.shrink_to_fit();
  EXPECT_GE(memory_footprint(s).bonds, 2u * (2 * sizeof(ParticleIndex) + 2 * sizeof(double) + 5 * sizeof(Vec3) +
                                               sizeof(double) + 1));
  s.pairs.row_start.assign(11, 0);
  s.pairs.resize_pairs(4);
  const MemoryFootprint with_pairs = memory_footprint(s);
  EXPECT_GE(with_pairs.pairs, 11 * sizeof(std::int32_t) + 4 * (sizeof(ParticleIndex) + 2 * sizeof(double) + sizeof(ContactHistory) + 1));
  EXPECT_EQ(with_pairs.total(), with_pairs.particles + with_pairs.pairs + with_pairs.wall_contacts + with_pairs.bonds +
                                    with_pairs.clumps);
}

}  // namespace
}  // namespace rollsim::dem
