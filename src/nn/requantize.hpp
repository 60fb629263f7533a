// Per-output-channel requantisation of int32 accumulators to int8, and the
// float twin of the fused activation.
#pragma once

#include <cstdint>

#include "nn/fixed_point.hpp"
#include "nn/op_params.hpp"
#include "nn/tensor.hpp"

namespace uno::nn {

// One entry per output channel; the zero point and clamp are shared.
struct ChannelRequant {
  const QuantizedMultiplier* multipliers = nullptr;
  std::int32_t zero_point = 0;
  ActivationRange range;
};

inline std::int8_t requantize(std::int32_t acc, QuantizedMultiplier m, std::int32_t zero_point, ActivationRange range) {
  const std::int64_t v = static_cast<std::int64_t>(multiply_by_quantized_multiplier(acc, m)) + zero_point;
  return static_cast<std::int8_t>(clamp_i32(v, range.min, range.max));
}

ActivationRange activation_range(Activation act, const QuantParams& out);

inline float apply_activation(float v, Activation act) {
  if (act == Activation::kNone) return v;
  if (v < 0.0f) return 0.0f;
  return act == Activation::kRelu6 && v > 6.0f ? 6.0f : v;
}

}  // namespace uno::nn
