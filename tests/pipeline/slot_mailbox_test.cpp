// SlotMailbox: FIFO while the reader keeps up, the oldest dropped (and
// counted) when it does not (claim_free(): nothing dropped, nothing free), a held slot never handed out twice, and the
// same with writer and reader on two threads (run under ThreadSanitizer by
// .ci/test): every value the reader sees is whole, in order, and read +
// dropped = written.
#include "pipeline/slot_mailbox.hpp"

#include <array>
#include <atomic>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

namespace uno::pipeline {
namespace {

// A value that a torn read would show: every word derives from seq.
struct Stamped {
  std::uint64_t seq = 0;
  std::array<std::uint64_t, 7> words{};

  static Stamped of(std::uint64_t seq) {
    Stamped s;
    s.seq = seq;
    for (std::size_t i = 0; i < s.words.size(); ++i) s.words[i] = seq * 0x9E3779B97F4A7C15ull + i;
    return s;
  }
  bool whole() const { return *this == of(seq); }
  bool operator==(const Stamped&) const = default;
};

TEST(SlotMailbox, IsFifoWhileTheReaderKeepsUp) {
  SlotMailbox<Stamped, 4> box;
  Stamped out;
  EXPECT_FALSE(box.pop(&out));
  for (std::uint64_t round = 0; round < 100; ++round) {
    for (std::uint64_t k = 0; k < 3; ++k) ASSERT_TRUE(box.push(Stamped::of(round * 3 + k)));
    for (std::uint64_t k = 0; k < 3; ++k) {
      ASSERT_TRUE(box.pop(&out));
      EXPECT_EQ(out.seq, round * 3 + k);
    }
  }
  EXPECT_FALSE(box.pop(&out));
  EXPECT_EQ(box.dropped(), 0u);
}

TEST(SlotMailbox, ClaimFreeNeverTakesAQueuedSlot) {
  SlotMailbox<Stamped, 4> box;
  for (std::uint64_t seq = 0; seq < 4; ++seq) {
    Stamped* slot = box.claim_free();
    ASSERT_NE(slot, nullptr);
    *slot = Stamped::of(seq);
    box.publish();
  }
  EXPECT_EQ(box.claim_free(), nullptr) << "every slot queued: nothing free, nothing dropped";
  EXPECT_EQ(box.dropped(), 0u);
  const Stamped* held = box.take();
  ASSERT_NE(held, nullptr);
  EXPECT_EQ(held->seq, 0u);
  EXPECT_EQ(box.claim_free(), nullptr) << "the reader's slot is not free until released";
  box.release();
  Stamped* slot = box.claim_free();
  ASSERT_NE(slot, nullptr);
  *slot = Stamped::of(4);
  box.publish();
  Stamped out;
  for (std::uint64_t seq = 1; seq < 5; ++seq) {
    ASSERT_TRUE(box.pop(&out));
    EXPECT_EQ(out.seq, seq) << "every queued value reaches the reader, in order";
  }
  EXPECT_EQ(box.dropped(), 0u);
}

TEST(SlotMailbox, FullMailboxDropsTheOldestAndCountsIt) {
  SlotMailbox<Stamped, 4> box;
  for (std::uint64_t seq = 0; seq < 10; ++seq) ASSERT_TRUE(box.push(Stamped::of(seq)));
  EXPECT_EQ(box.overwritten(), 6u);
  EXPECT_EQ(box.refused(), 0u);
  Stamped out;
  for (std::uint64_t seq = 6; seq < 10; ++seq) {
    ASSERT_TRUE(box.pop(&out));
    EXPECT_EQ(out.seq, seq) << "the newest four remain, oldest first";
  }
  EXPECT_FALSE(box.pop(&out));
}

// The slot the reader holds is neither free nor queued: the writer cycles
// through the others and never hands it out.
TEST(SlotMailbox, SlotHeldByTheReaderIsNeverClaimed) {
  SlotMailbox<Stamped, 3> box;
  ASSERT_TRUE(box.push(Stamped::of(1)));
  const Stamped* held = box.take();
  ASSERT_NE(held, nullptr);
  for (std::uint64_t seq = 2; seq < 20; ++seq) {
    Stamped* slot = box.claim();
    ASSERT_NE(slot, nullptr);
    EXPECT_NE(slot, held);
    *slot = Stamped::of(seq);
    box.publish();
  }
  EXPECT_EQ(held->seq, 1u);
  box.release();
  Stamped out;
  ASSERT_TRUE(box.pop(&out));
  EXPECT_EQ(out.seq, 18u);
  ASSERT_TRUE(box.pop(&out));
  EXPECT_EQ(out.seq, 19u);
  EXPECT_FALSE(box.pop(&out));
  EXPECT_EQ(box.overwritten(), 16u);
}

TEST(SlotMailbox, SlotsCanBeSetUpBeforeUse) {
  SlotMailbox<Stamped, 5> box;
  std::uint64_t n = 0;
  box.for_each_slot([&n](Stamped& s) { s.seq = 100 + n++; });
  EXPECT_EQ(n, 5u);
  Stamped* slot = box.claim();
  ASSERT_NE(slot, nullptr);
  EXPECT_EQ(slot->seq, 100u) << "slot 0 comes out first";
}

// A fast writer and a reader that sometimes dawdles: whatever the
// interleaving, each value read is whole (no slot is written while read),
// sequence numbers only grow (drops remove the oldest, never reorder), and
// nothing is lost without being counted.
TEST(SlotMailbox, TwoThreadsNeverTearReorderOrLoseUncounted) {
  constexpr std::uint64_t kValues = 50'000;
  SlotMailbox<Stamped, 4> box;
  std::atomic<bool> done{false};
  std::thread writer([&] {
    for (std::uint64_t seq = 1; seq <= kValues; ++seq) {
      if (Stamped* slot = box.claim()) {
        *slot = Stamped::of(seq);
        box.publish();
      }
    }
    done.store(true, std::memory_order_release);
  });
  std::uint64_t read = 0, last = 0, torn = 0, reordered = 0;
  const auto read_one = [&] {
    const Stamped* slot = box.take();
    if (slot == nullptr) return false;
    torn += slot->whole() ? 0 : 1;
    reordered += slot->seq > last ? 0 : 1;
    last = slot->seq;
    box.release();
    ++read;
    return true;
  };
  while (!done.load(std::memory_order_acquire)) {
    if (!read_one() || read % 64 == 0) std::this_thread::yield();
  }
  writer.join();
  while (read_one()) {
  }
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(reordered, 0u);
  EXPECT_EQ(last, kValues) << "the newest value always arrives";
  EXPECT_EQ(read + box.dropped(), kValues);
  EXPECT_GT(read, 0u);
}

}  // namespace
}  // namespace uno::pipeline
