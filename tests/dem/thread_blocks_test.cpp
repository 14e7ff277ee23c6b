// The force loop's split of the pair-list rows among threads: it starts from equal pair counts, moves work
// from the slower thread to the faster one, damped and bounded, and always covers every row exactly once.
#include <gtest/gtest.h>

#include <vector>

#include "dem/thread_blocks.h"

namespace rollsim::dem {
namespace {

// 100 rows of 3 pairs each: row_start = 0, 3, 6, ... 300
std::vector<std::int32_t> even_rows() {
  std::vector<std::int32_t> rs;
  for (int i = 0; i <= 100; ++i) rs.push_back(3 * i);
  return rs;
}

TEST(ThreadBlocks, StartsFromEqualPairCountsAndCoversEveryRowOnce) {
  ThreadBlocks b;
  b.prepare(3);
  const auto rs = even_rows();
  size_t next = 0;
  for (int t = 0; t < 3; ++t) {
    const auto [begin, end] = b.rows(rs, 100, t);
    EXPECT_EQ(begin, next);
    EXPECT_NEAR(static_cast<double>(end - begin), 100.0 / 3.0, 1.0);
    next = end;
  }
  EXPECT_EQ(next, 100u);
}

TEST(ThreadBlocks, MovesWorkTowardsTheFasterThreadDampedAndBounded) {
  ThreadBlocks b;
  b.prepare(2);
  // thread 1 takes twice as long for the same share: the equal-time split is 2/3 : 1/3
  b.record(0, 1.0e-3);
  b.record(1, 2.0e-3);
  b.rebalance();
  EXPECT_NEAR(b.share(0), 0.5 + ThreadBlocks::kMaxMove, 1e-12);  // a quarter of the way would be 0.54: bounded
  EXPECT_NEAR(b.share(0) + b.share(1), 1.0, 1e-12);
  // keep feeding times proportional to share / speed: it settles at the equal-time split
  for (int step = 0; step < 400; ++step) {
    b.record(0, b.share(0) * 2.0e-3);
    b.record(1, b.share(1) * 4.0e-3);
    b.rebalance();
  }
  EXPECT_NEAR(b.share(0), 2.0 / 3.0, 1e-3);
}

TEST(ThreadBlocks, KeepsTheSplitWithoutTimesAndResetsForAnotherTeam) {
  ThreadBlocks b;
  b.prepare(2);
  b.record(0, 1.0e-3);  // thread 1 never reported
  b.rebalance();
  EXPECT_DOUBLE_EQ(b.share(0), 0.5);
  b.record(1, 3.0e-3);
  b.rebalance();
  EXPECT_GT(b.share(0), 0.5);
  b.prepare(4);
  for (int t = 0; t < 4; ++t) EXPECT_DOUBLE_EQ(b.share(t), 0.25);
}

TEST(ThreadBlocks, NoShareFallsBelowTheFloor) {
  ThreadBlocks b;
  b.prepare(2);
  for (int step = 0; step < 1000; ++step) {
    b.record(0, 1.0);  // thread 0 hopelessly slow
    b.record(1, 1.0e-6);
    b.rebalance();
  }
  EXPECT_GE(b.share(0), ThreadBlocks::kMinShare * 0.9);  // the floor, less the renormalisation
  const auto rs = even_rows();
  EXPECT_GE(b.rows(rs, 100, 0).second, 1u);  // thread 0 keeps a row
}

}  // namespace
}  // namespace rollsim::dem
