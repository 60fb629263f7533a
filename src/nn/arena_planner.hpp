// Greedy offset planner for the activation arena: buffers are placed from
// the largest down, each at the lowest aligned offset where it overlaps no
// already placed buffer that is alive at the same time. Memory of tensors
// that are dead is thereby reused. Deterministic: ties break by index.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace uno::nn {

// Alive from step `first` to step `last`, inclusive (a step is one layer).
struct BufferLifetime {
  std::size_t bytes = 0;
  std::int32_t first = 0;
  std::int32_t last = 0;
};

// Fills offsets (one per buffer, buffers.size() <= kMaxTensors) and returns
// the arena size in bytes; 0-byte buffers get offset 0.
std::size_t plan_arena(std::span<const BufferLifetime> buffers, std::span<std::size_t> offsets);

}  // namespace uno::nn
