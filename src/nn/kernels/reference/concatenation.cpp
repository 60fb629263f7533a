#include "nn/kernels/reference/concatenation.hpp"

#include <cstddef>

namespace uno::nn::reference {
namespace {

// |centred| <= 255: shifted up by 16 bits first, the high mul's rounding
// falls 16 bits below the output LSB and only the final rounding remains
// (gemmlowp's two-step rounding would otherwise cost up to 0.75 LSB here).
constexpr int kConcatPreShift = 16;

}  // namespace

void concatenation(std::span<const ConcatInput> inputs, std::int32_t out_zero_point, const Int8Out& out) {
  const auto pixels = static_cast<std::size_t>(out.shape.h) * static_cast<std::size_t>(out.shape.w);
  const auto out_c = static_cast<std::size_t>(out.shape.c);
  std::size_t channel0 = 0;
  for (const ConcatInput& input : inputs) {
    const auto c = static_cast<std::size_t>(input.tensor.shape.c);
    const QuantizedMultiplier pre_shifted{input.multiplier.multiplier, input.multiplier.shift - kConcatPreShift};
    for (std::size_t p = 0; p < pixels; ++p) {
      const std::int8_t* x = input.tensor.data + p * c;
      std::int8_t* y = out.data + p * out_c + channel0;
      for (std::size_t ch = 0; ch < c; ++ch) {
        if (input.identity) {
          y[ch] = x[ch];
          continue;
        }
        const std::int32_t centred = static_cast<std::int32_t>(x[ch]) - input.tensor.zero_point;
        const std::int64_t v = static_cast<std::int64_t>(
                                   multiply_by_quantized_multiplier(centred * (1 << kConcatPreShift), pre_shifted)) +
                               out_zero_point;
        y[ch] = static_cast<std::int8_t>(clamp_i32(v, -128, 127));
      }
    }
    channel0 += c;
  }
}

void concatenation_float(std::span<const FloatIn> inputs, const FloatOut& out) {
  const auto pixels = static_cast<std::size_t>(out.shape.h) * static_cast<std::size_t>(out.shape.w);
  const auto out_c = static_cast<std::size_t>(out.shape.c);
  std::size_t channel0 = 0;
  for (const FloatIn& input : inputs) {
    const auto c = static_cast<std::size_t>(input.shape.c);
    for (std::size_t p = 0; p < pixels; ++p) {
      for (std::size_t ch = 0; ch < c; ++ch) out.data[p * out_c + channel0 + ch] = input.data[p * c + ch];
    }
    channel0 += c;
  }
}

}  // namespace uno::nn::reference
