// The memory policy (core/memory_policy.hpp). What it buys is measured, not tested: the benchmarks run
// under it (docs/benchmarks.md, 2026-12-17: the 1M-quad Boolean's four results); glibc's trimming
// depends on the heap's history too much for a synthetic fill to show it reliably.
#include <gtest/gtest.h>

#include <cstdint>

#include "core/memory_policy.hpp"

namespace airclay {
namespace {

TEST(MemoryPolicy, KeepsAnEighthOfTheRamBetweenHalfAGigabyteAndTwo) {
  const std::int64_t kept = freed_memory_kept_bytes();
  EXPECT_GE(kept, std::int64_t(512) << 20);
  EXPECT_LT(kept, std::int64_t(2) << 30);
}

}  // namespace
}  // namespace airclay
