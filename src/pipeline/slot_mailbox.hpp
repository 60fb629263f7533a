// SlotMailbox: a bounded single-writer / single-reader mailbox of
// preallocated slots whose writer never waits. It is how a real-time thread
// hands what it produced (an estimate, a frame's copy) to a sender thread
// that may fall behind (a slow link, a starved core).
//
//   writer: Slot* s = claim() -> fill *s -> publish()
//   reader: const Slot* s = take() -> read *s -> release()
//
// When the reader is behind and every slot is queued, claim() takes back
// the OLDEST queued slot (its contents are lost, and counted) and hands it
// out again: the reader always gets the newest, as a viewer or a flight
// controller wants, and a slow reader never grows memory or stalls the
// writer. Slots are allocated with the mailbox; nothing allocates after.
//
// Built on two SpscRings of slot indices (as SlotChannel): `free` carries
// slots back to the writer, `queued` carries filled ones to the reader.
// The writer's drop of the oldest is SpscRing::try_drop_oldest, which
// claims the index with a compare-exchange against the reader's pop: an
// index is either read or dropped, never both, so the slot contents need
// no synchronisation of their own (the rings' release/acquire carries them).
#pragma once

#include <array>
#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "pipeline/spsc_ring.hpp"

namespace uno::pipeline {

template <typename Slot, std::size_t kSlots>
class SlotMailbox {
  // One slot the writer fills, one the reader reads, at least one queued.
  static_assert(kSlots >= 3, "a mailbox needs a slot for each side and one in between");

 public:
  static constexpr std::size_t capacity() { return kSlots; }

  SlotMailbox() {
    for (std::size_t i = 0; i < kSlots; ++i) free_.try_push(static_cast<SlotIndex>(i));
  }
  SlotMailbox(const SlotMailbox&) = delete;
  SlotMailbox& operator=(const SlotMailbox&) = delete;

  // Configuration only, before either side runs (e.g. to size buffers a slot owns).
  template <typename F>
  void for_each_slot(F&& f) {
    for (Slot& slot : slots_) f(slot);
  }

  // ---- writer ----
  // A slot to fill: a free one, else the oldest queued one (dropped). nullptr
  // only when the reader emptied the queue while the writer looked (the
  // writer preempted between its two attempts); counted as a refusal.
  Slot* claim() {
    for (int attempt = 0; attempt < 2; ++attempt) {
      if (auto index = free_.try_pop()) return hold(*index);
      if (auto index = queued_.try_drop_oldest()) {
        overwritten_.fetch_add(1, std::memory_order_relaxed);
        return hold(*index);
      }
    }
    refused_.fetch_add(1, std::memory_order_relaxed);
    return nullptr;
  }
  // A free slot only, never a queued one: nullptr when the reader holds or
  // has queued every slot. For a writer that would rather wait a frame than
  // lose what is queued (a recording: the MCAP file's frame copies).
  Slot* claim_free() {
    if (auto index = free_.try_pop()) return hold(*index);
    return nullptr;
  }
  // Hands the slot of the last claim() or claim_free() to the reader.
  void publish() { queued_.try_push(claimed_); }  // cannot fail: the ring has room for every slot
  // claim(), copy, publish(); false if value was refused.
  bool push(const Slot& value) {
    Slot* slot = claim();
    if (slot == nullptr) return false;
    *slot = value;
    publish();
    return true;
  }

  // ---- reader ----
  // The oldest queued slot, nullptr when none; release() it when done.
  const Slot* take() {
    const auto index = queued_.try_pop();
    if (!index) return nullptr;
    taken_ = *index;
    return &slots_[*index];
  }
  void release() { free_.try_push(taken_); }
  // take(), copy, release(); false when empty.
  bool pop(Slot* out) {
    const Slot* slot = take();
    if (slot == nullptr) return false;
    *out = *slot;
    release();
    return true;
  }

  // Queued slots the writer took back (their contents never reached the reader).
  std::uint64_t overwritten() const { return overwritten_.load(std::memory_order_relaxed); }
  // Values the writer could not place at all (see claim()).
  std::uint64_t refused() const { return refused_.load(std::memory_order_relaxed); }
  std::uint64_t dropped() const { return overwritten() + refused(); }

 private:
  Slot* hold(SlotIndex index) {
    claimed_ = index;
    return &slots_[index];
  }

  std::array<Slot, kSlots> slots_{};
  // Rings have power-of-two capacities; kSlots need not.
  SpscRing<std::bit_ceil(kSlots)> free_;
  SpscRing<std::bit_ceil(kSlots)> queued_;
  alignas(kCacheLineBytes) SlotIndex claimed_ = 0;  // writer only
  alignas(kCacheLineBytes) SlotIndex taken_ = 0;    // reader only
  std::atomic<std::uint64_t> overwritten_{0}, refused_{0};
};

}  // namespace uno::pipeline
