#include "nn/arena_planner.hpp"

#include <array>

#include "nn/capacities.hpp"

namespace uno::nn {
namespace {

std::size_t align_up(std::size_t v) { return (v + kArenaAlignment - 1) / kArenaAlignment * kArenaAlignment; }

bool alive_together(const BufferLifetime& a, const BufferLifetime& b) { return a.first <= b.last && b.first <= a.last; }

// Largest first; equal sizes in index order (a stable insertion sort).
std::size_t placement_order(std::span<const BufferLifetime> buffers, std::array<std::int32_t, kMaxTensors>& order) {
  const std::size_t n = buffers.size() < order.size() ? buffers.size() : order.size();
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t j = i;
    while (j > 0 && buffers[static_cast<std::size_t>(order[j - 1])].bytes < buffers[i].bytes) {
      order[j] = order[j - 1];
      --j;
    }
    order[j] = static_cast<std::int32_t>(i);
  }
  return n;
}

}  // namespace

std::size_t plan_arena(std::span<const BufferLifetime> buffers, std::span<std::size_t> offsets) {
  std::array<std::int32_t, kMaxTensors> order{};
  const std::size_t n = placement_order(buffers, order);
  std::size_t arena_bytes = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const auto i = static_cast<std::size_t>(order[k]);
    const BufferLifetime& b = buffers[i];
    std::size_t offset = 0;
    // Bump past every conflicting placed buffer until none conflicts: any
    // offset skipped over would overlap the buffer that caused the bump.
    for (bool moved = b.bytes > 0; moved;) {
      moved = false;
      for (std::size_t p = 0; p < k; ++p) {
        const auto q = static_cast<std::size_t>(order[p]);
        const BufferLifetime& placed = buffers[q];
        if (placed.bytes == 0 || !alive_together(b, placed)) continue;
        if (offset < offsets[q] + placed.bytes && offsets[q] < offset + b.bytes) {
          offset = align_up(offsets[q] + placed.bytes);
          moved = true;
        }
      }
    }
    offsets[i] = offset;
    if (offset + b.bytes > arena_bytes) arena_bytes = offset + b.bytes;
  }
  return align_up(arena_bytes);
}

}  // namespace uno::nn
