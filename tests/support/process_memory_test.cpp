// The process's resident set read from /proc/self/status, and its high-water mark reset: 64 MiB touched and freed
// raise the peak by as much; after a reset the peak is back near the current resident set.
#include "support/process_memory.h"

#include <gtest/gtest.h>

#include <cstring>
#include <memory>

namespace rollsim::support {
namespace {

TEST(ProcessMemory, PeakFollowsTouchedMemoryAndResetsToTheCurrentResidentSet) {
  const auto before = resident_bytes();
  ASSERT_TRUE(before.has_value()) << "no /proc/self/status";
  constexpr std::size_t kBytes = 64u << 20;
  {
    std::unique_ptr<char[]> block(new char[kBytes]);
    std::memset(block.get(), 1, kBytes);  // touched: resident
    const auto during = resident_bytes();
    ASSERT_TRUE(during.has_value());
    EXPECT_GE(*during, *before + kBytes - (1u << 20));
    EXPECT_GE(*peak_resident_bytes(), *during);
  }  // freed: a block this large is returned to the system at once (mmap'd by malloc)
  const auto after = resident_bytes();
  EXPECT_LT(*after, *before + (8u << 20));
  EXPECT_GE(*peak_resident_bytes(), *before + kBytes - (1u << 20));  // the peak remembers it
  if (!reset_peak_resident()) GTEST_SKIP() << "the system does not allow resetting the peak (/proc/self/clear_refs)";
  EXPECT_LT(*peak_resident_bytes(), *after + (8u << 20));  // forgotten
}

}  // namespace
}  // namespace rollsim::support
