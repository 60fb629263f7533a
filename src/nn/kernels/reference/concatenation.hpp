// Concatenation along the channel axis of maps of equal height and width.
// An input whose quantisation differs from the output's is requantised
// (integer multiplier); an equal one is copied.
#pragma once

#include <cstdint>
#include <span>

#include "nn/fixed_point.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::reference {

// multipliers[i]: input i's scale / output scale; identity[i]: copy as is.
struct ConcatInput {
  Int8In tensor;
  QuantizedMultiplier multiplier;
  bool identity = true;
};

void concatenation(std::span<const ConcatInput> inputs, std::int32_t out_zero_point, const Int8Out& out);

void concatenation_float(std::span<const FloatIn> inputs, const FloatOut& out);

}  // namespace uno::nn::reference
