// SpscRing: FIFO order, capacity, wrap-around, dropping the oldest entry,
// and the same properties with producer and consumer on two threads (run
// under ThreadSanitizer by .ci/test).
#include "pipeline/spsc_ring.hpp"

#include <cstdint>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace uno::pipeline {
namespace {

using Ring = SpscRing<8>;

TEST(SpscRing, IsFifoAndHoldsExactlyItsCapacity) {
  Ring ring;
  EXPECT_FALSE(ring.try_pop().has_value());
  for (SlotIndex i = 0; i < Ring::capacity(); ++i) ASSERT_TRUE(ring.try_push(i));
  EXPECT_FALSE(ring.try_push(99)) << "full";
  EXPECT_EQ(ring.size_approx(), Ring::capacity());
  for (SlotIndex i = 0; i < Ring::capacity(); ++i) EXPECT_EQ(ring.try_pop(), std::optional<SlotIndex>(i));
  EXPECT_FALSE(ring.try_pop().has_value()) << "empty";
}

TEST(SpscRing, WrapsAroundManyTimes) {
  Ring ring;
  SlotIndex next_in = 0;
  SlotIndex next_out = 0;
  for (int round = 0; round < 1000; ++round) {
    for (int k = 0; k < 5; ++k) ASSERT_TRUE(ring.try_push(next_in++));
    for (int k = 0; k < 5; ++k) ASSERT_EQ(ring.try_pop(), std::optional<SlotIndex>(next_out++));
  }
}

TEST(SpscRing, DropOldestTakesTheTailEntry) {
  Ring ring;
  for (SlotIndex i = 10; i < 14; ++i) ASSERT_TRUE(ring.try_push(i));
  EXPECT_EQ(ring.try_drop_oldest(), std::optional<SlotIndex>(10));
  EXPECT_EQ(ring.try_pop(), std::optional<SlotIndex>(11));
  EXPECT_EQ(ring.try_drop_oldest(), std::optional<SlotIndex>(12));
  EXPECT_EQ(ring.try_pop(), std::optional<SlotIndex>(13));
  EXPECT_FALSE(ring.try_drop_oldest().has_value());
}

// Replay-style: the producer waits when full, the consumer when empty;
// every value arrives once, in order.
TEST(SpscRing, TwoThreadsBlockingTransferKeepsEveryValueInOrder) {
  // Small on purpose: with a ring of 8 nearly every transfer is a futex
  // wake-up, slow on a loaded machine and slower still under TSan.
  constexpr SlotIndex kValues = 20'000;
  Ring ring;
  std::thread producer([&ring] {
    for (SlotIndex i = 0; i < kValues; ++i) ring.push_wait(i);
    ring.push_wait(kEndOfStream);
  });
  SlotIndex expected = 0;
  bool in_order = true;
  for (SlotIndex v = ring.pop_wait(); v != kEndOfStream; v = ring.pop_wait()) in_order = in_order && v == expected++;
  producer.join();
  EXPECT_TRUE(in_order);
  EXPECT_EQ(expected, kValues);
}

// Live-style: the producer never waits (drops the oldest when full) while
// the consumer pops concurrently. Every value is either consumed or dropped,
// exactly once, and the consumer sees an increasing sequence.
TEST(SpscRing, TwoThreadsWithDropsAccountForEveryValueOnce) {
  constexpr SlotIndex kValues = 50'000;
  Ring ring;
  std::vector<std::uint8_t> dropped(kValues, 0);
  std::thread producer([&ring, &dropped] {
    for (SlotIndex i = 0; i < kValues; ++i) {
      while (!ring.try_push(i)) {
        if (auto old = ring.try_drop_oldest()) dropped[*old] = 1;
      }
    }
    ring.push_wait(kEndOfStream);
  });
  std::vector<std::uint8_t> consumed(kValues, 0);
  SlotIndex last = 0;
  bool increasing = true;
  bool first = true;
  for (SlotIndex v = ring.pop_wait(); v != kEndOfStream; v = ring.pop_wait()) {
    increasing = increasing && (first || v > last);
    first = false;
    last = v;
    consumed[v] = 1;
  }
  producer.join();
  EXPECT_TRUE(increasing);
  std::size_t neither_or_both = 0;
  for (SlotIndex i = 0; i < kValues; ++i) neither_or_both += (consumed[i] + dropped[i]) == 1 ? 0 : 1;
  EXPECT_EQ(neither_or_both, 0u);
  EXPECT_EQ(consumed[kValues - 1], 1) << "the newest value is never dropped";
}

}  // namespace
}  // namespace uno::pipeline
