// Fixed capacities of a graph: every table of the engine is a std::array of
// these sizes, so describing and planning a model never touches the heap.
#pragma once

#include <cstddef>

namespace uno::nn {

inline constexpr int kMaxTensors = 96;
inline constexpr int kMaxLayers = 80;
inline constexpr int kMaxLayerInputs = 4;  // concatenation's limit; the others take 1 or 2
inline constexpr int kMaxGraphInputs = 4;
inline constexpr int kMaxGraphOutputs = 4;
inline constexpr int kMaxDisplacement = 8;  // correlation window half-width, px
inline constexpr int kMaxKernel = 7;
inline constexpr int kMaxGlobalPoolPixels = 32768;  // 255 * 2^15 * 2^8 < 2^31: the global average's sum fits
inline constexpr std::size_t kArenaAlignment = 16;  // every tensor starts on a 16-byte boundary (SIMD loads)

}  // namespace uno::nn
