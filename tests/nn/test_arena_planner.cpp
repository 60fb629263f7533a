// The greedy arena planner: dead tensors' memory is reused, buffers alive at
// the same time never overlap, offsets are aligned.
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "nn/arena_planner.hpp"
#include "nn/capacities.hpp"

namespace uno::nn {
namespace {

// A(0-1) and C(2-3) never live together: C reuses A's bytes, B sits above.
TEST(ArenaPlanner, ReusesMemoryOfDeadBuffers) {
  const BufferLifetime buffers[] = {{100, 0, 1}, {100, 1, 2}, {100, 2, 3}};
  std::size_t offsets[3] = {};
  EXPECT_EQ(plan_arena(buffers, offsets), 224u);  // 112 + 100, aligned to 16
  EXPECT_EQ(offsets[0], 0u);
  EXPECT_EQ(offsets[1], 112u);
  EXPECT_EQ(offsets[2], 0u);
}

TEST(ArenaPlanner, LargestFirstFillsTheGaps) {
  // The big buffer goes first at 0; the two small ones, alive together with
  // it, stack above; a late one reuses the big one's place.
  const BufferLifetime buffers[] = {{32, 0, 2}, {1000, 0, 1}, {32, 1, 2}, {500, 2, 3}};
  std::size_t offsets[4] = {};
  EXPECT_EQ(plan_arena(buffers, offsets), 1072u);
  EXPECT_EQ(offsets[1], 0u);
  EXPECT_EQ(offsets[3], 0u);
  EXPECT_EQ(offsets[0], 1008u);
  EXPECT_EQ(offsets[2], 1040u);
}

TEST(ArenaPlanner, RandomLifetimesNeverOverlapWhenAlive) {
  Prng prng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const auto n = 1 + static_cast<std::size_t>(prng.uniform(static_cast<std::uint32_t>(kMaxTensors)));
    std::vector<BufferLifetime> buffers(n);
    std::size_t total = 0;
    for (auto& b : buffers) {
      b.bytes = prng.uniform(5000);
      b.first = static_cast<std::int32_t>(prng.uniform(40));
      b.last = b.first + static_cast<std::int32_t>(prng.uniform(6));
      total += (b.bytes + 15) / 16 * 16;
    }
    std::vector<std::size_t> offsets(n);
    const std::size_t bytes = plan_arena(buffers, offsets);
    EXPECT_LE(bytes, total);
    for (std::size_t i = 0; i < n; ++i) {
      EXPECT_EQ(offsets[i] % kArenaAlignment, 0u);
      EXPECT_LE(offsets[i] + buffers[i].bytes, bytes);
      for (std::size_t j = i + 1; j < n; ++j) {
        const bool together = buffers[i].first <= buffers[j].last && buffers[j].first <= buffers[i].last;
        const bool overlap = offsets[i] < offsets[j] + buffers[j].bytes && offsets[j] < offsets[i] + buffers[i].bytes;
        if (together && buffers[i].bytes > 0 && buffers[j].bytes > 0) {
          ASSERT_FALSE(overlap) << trial << " " << i << " " << j;
        }
      }
    }
  }
}

}  // namespace
}  // namespace uno::nn
