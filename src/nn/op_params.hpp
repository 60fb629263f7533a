// Parameters of the layers, shared by the int8 kernels, their float
// references and the graph. Weights are borrowed: the caller (a test, the
// model loader) owns the bytes and keeps them alive as long as the graph.
#pragma once

#include <cstdint>

namespace uno::nn {

// Fused into the requantisation clamp, as TFLite does.
enum class Activation : std::uint8_t { kNone = 0, kRelu = 1, kRelu6 = 2 };

struct ConvGeometry {
  std::int32_t kernel = 3;  // square kernel
  std::int32_t stride = 1;
  std::int32_t pad = 1;  // zero (real zero) rows/columns on every side
};

struct PoolGeometry {
  std::int32_t kernel = 2;
  std::int32_t stride = 2;
  std::int32_t pad = 0;  // padded taps are skipped (not counted in averages)
};

// Symmetric int8 weights with one scale per output channel (per row of a
// linear layer), and an int32 bias at scale input_scale * weight_scale.
struct Weights {
  const std::int8_t* data = nullptr;
  const float* scales = nullptr;
  const std::int32_t* bias = nullptr;  // may be null: no bias
};

// Output value range of a fused activation, in the quantised domain.
struct ActivationRange {
  std::int32_t min = -128;
  std::int32_t max = 127;
};

}  // namespace uno::nn
