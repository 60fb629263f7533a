// SlotChannel: the slots one stage fills and the next reads, with the two
// rings that pass them back and forth.
//
//   producer: i = free.pop   -> fill slot(i) -> filled.push(i)
//   consumer: i = filled.pop -> read slot(i) -> free.push(i)
//
// The slots are allocated once, with the channel; a slot is owned by
// exactly one side at a time (the one that popped its index), so slots need
// no synchronisation of their own: the rings' release/acquire pairs carry
// the slot contents across.
#pragma once

#include <array>
#include <cstddef>

#include "pipeline/spsc_ring.hpp"

namespace uno::pipeline {

template <typename Slot, std::size_t kSlots, std::size_t kRingCapacity>
class SlotChannel {
  // The filled ring holds every slot plus the end-of-stream marker, so a
  // push to it never waits; the free ring holds every slot.
  static_assert(kRingCapacity >= kSlots + 1, "the filled ring must have room for every slot and the end marker");
  static_assert(kSlots >= 2, "a stage must be able to fill one slot while the next reads another");

 public:
  static constexpr std::size_t kSlotCount = kSlots;
  using Ring = SpscRing<kRingCapacity>;

  SlotChannel() {
    for (std::size_t i = 0; i < kSlots; ++i) free_.try_push(static_cast<SlotIndex>(i));
  }
  SlotChannel(const SlotChannel&) = delete;
  SlotChannel& operator=(const SlotChannel&) = delete;

  Slot& slot(SlotIndex index) { return slots_[index]; }
  Ring& free_ring() { return free_; }
  Ring& filled_ring() { return filled_; }

 private:
  std::array<Slot, kSlots> slots_{};
  Ring free_;
  Ring filled_;
};

}  // namespace uno::pipeline
