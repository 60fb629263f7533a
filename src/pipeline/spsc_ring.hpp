// SpscRing: a lock-free single-producer / single-consumer ring of slot
// indices, the link between two pipeline stages.
//
// It carries indices (into a SlotPool allocated once), never pixels: a
// stage hands a whole frame to the next by pushing one u32. Capacity is a
// power of two so that positions wrap with a mask; head and tail are
// free-running u32 counters (unsigned wrap-around keeps head - tail exact).
//
// Memory order: the producer writes an entry, then publishes it with a
// release store of head; the consumer's acquire load of head makes the entry
// (and the slot it names) visible. Symmetrically the consumer releases
// tail, so the producer never reuses an entry (or a slot) still being read.
// head and tail sit on their own cache lines: each is written by one side
// only, and sharing a line would make every push and pop a line transfer.
//
// Live capture must never block and must drop the OLDEST unprocessed frame
// when the consumer is behind: try_drop_oldest() lets the producer take back
// the entry at the tail. That is the one place where both sides move tail,
// so the consumer advances it with a compare-exchange too, and entries are
// atomics (the producer may refill a dropped entry while a consumer that
// lost the race is reading it; that read is then discarded).
//
// Blocking waits use C++20 atomic wait/notify (a futex on Linux): no
// spinning on the two shared cores, and no mutex anywhere.
#pragma once

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace uno::pipeline {

using SlotIndex = std::uint32_t;

// In-band end-of-stream marker: the last entry a producer pushes.
inline constexpr SlotIndex kEndOfStream = 0xFFFFFFFFu;

// Not std::hardware_destructive_interference_size: GCC warns that its value
// may differ between compilations (-Winterference-size), and 64 bytes is the
// line size of every core uno targets (x86-64, Cortex-A53/A72/A76).
inline constexpr std::size_t kCacheLineBytes = 64;

template <std::size_t kCapacity>
class SpscRing {
  static_assert(kCapacity >= 2 && (kCapacity & (kCapacity - 1)) == 0, "capacity must be a power of two");
  static_assert(kCapacity <= (std::size_t{1} << 31), "head - tail must fit in a u32");
  static constexpr std::uint32_t kMask = static_cast<std::uint32_t>(kCapacity - 1);

 public:
  static constexpr std::size_t capacity() { return kCapacity; }

  // ---- producer side ----
  bool try_push(SlotIndex value) {
    const std::uint32_t head = head_.load(std::memory_order_relaxed);
    if (head - tail_.load(std::memory_order_acquire) == kCapacity) return false;
    entries_[head & kMask].store(value, std::memory_order_relaxed);
    head_.store(head + 1, std::memory_order_release);
    head_.notify_one();
    return true;
  }

  // Waits while the ring is full (replay: the producer keeps pace).
  void push_wait(SlotIndex value) {
    while (!try_push(value)) {
      const std::uint32_t tail = tail_.load(std::memory_order_acquire);
      if (head_.load(std::memory_order_relaxed) - tail == kCapacity) tail_.wait(tail, std::memory_order_acquire);
    }
  }

  // Takes back the oldest entry (live capture dropping a stale frame);
  // nullopt when the consumer has emptied the ring first.
  std::optional<SlotIndex> try_drop_oldest() { return take_tail(); }

  // ---- consumer side ----
  std::optional<SlotIndex> try_pop() { return take_tail(); }

  // Waits while the ring is empty.
  SlotIndex pop_wait() {
    for (;;) {
      if (auto value = try_pop()) return *value;
      const std::uint32_t head = head_.load(std::memory_order_acquire);
      if (head == tail_.load(std::memory_order_acquire)) head_.wait(head, std::memory_order_acquire);
    }
  }

  // Entries queued; exact only when both sides are quiet (tests, summaries).
  std::size_t size_approx() const {
    return head_.load(std::memory_order_acquire) - tail_.load(std::memory_order_acquire);
  }

 private:
  // Claims the entry at tail if the ring is not empty. head is reloaded
  // after every lost race: the winner may have moved tail past the head
  // value read before (tail never passes the current head).
  std::optional<SlotIndex> take_tail() {
    std::uint32_t tail = tail_.load(std::memory_order_acquire);
    for (;;) {
      if (tail == head_.load(std::memory_order_acquire)) return std::nullopt;
      const SlotIndex value = entries_[tail & kMask].load(std::memory_order_relaxed);
      if (tail_.compare_exchange_weak(tail, tail + 1, std::memory_order_acq_rel, std::memory_order_acquire)) {
        tail_.notify_one();
        return value;
      }
    }
  }

  alignas(kCacheLineBytes) std::atomic<std::uint32_t> head_{0};  // next position to write
  alignas(kCacheLineBytes) std::atomic<std::uint32_t> tail_{0};  // oldest unread position
  alignas(kCacheLineBytes) std::array<std::atomic<SlotIndex>, kCapacity> entries_{};
};

}  // namespace uno::pipeline
