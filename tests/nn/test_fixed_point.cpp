// Exact values of the fixed-point primitives, computed by hand.
#include <cmath>
#include <cstdio>
#include <limits>

#include <gtest/gtest.h>

#include "nn/fixed_point.hpp"
#include "nn/kernels/reference/activation_lut.hpp"

namespace uno::nn {
namespace {

constexpr std::int32_t kHalf = std::int32_t{1} << 30;  // 0.5 in Q0.31

TEST(FixedPoint, SaturatingRoundingDoublingHighMul) {
  EXPECT_EQ(saturating_rounding_doubling_high_mul(kHalf, kHalf), std::int32_t{1} << 29);
  EXPECT_EQ(saturating_rounding_doubling_high_mul(3, kHalf), 2);    // 1.5 -> 2
  EXPECT_EQ(saturating_rounding_doubling_high_mul(-3, kHalf), -1);  // -1.5 -> -1 (gemmlowp's nudge)
  EXPECT_EQ(saturating_rounding_doubling_high_mul(-5, kHalf), -2);  // -2.5 -> -2
  EXPECT_EQ(saturating_rounding_doubling_high_mul(5, kHalf), 3);    // 2.5 -> 3
  EXPECT_EQ(saturating_rounding_doubling_high_mul(-7, kHalf), -3);  // -3.5 -> -3
  EXPECT_EQ(saturating_rounding_doubling_high_mul(1000, 0), 0);
  constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
  EXPECT_EQ(saturating_rounding_doubling_high_mul(kMin, kMin), std::numeric_limits<std::int32_t>::max());
  EXPECT_EQ(saturating_rounding_doubling_high_mul(kMin, kHalf), -kHalf);
}

TEST(FixedPoint, RoundingDivideByPowerOfTwoRoundsHalvesAwayFromZero) {
  EXPECT_EQ(rounding_divide_by_pot(3, 1), 2);
  EXPECT_EQ(rounding_divide_by_pot(-3, 1), -2);
  EXPECT_EQ(rounding_divide_by_pot(-1, 1), -1);
  EXPECT_EQ(rounding_divide_by_pot(5, 2), 1);    // 1.25
  EXPECT_EQ(rounding_divide_by_pot(6, 2), 2);    // 1.5
  EXPECT_EQ(rounding_divide_by_pot(-6, 2), -2);  // -1.5
  EXPECT_EQ(rounding_divide_by_pot(-5, 2), -1);  // -1.25
  EXPECT_EQ(rounding_divide_by_pot(7, 0), 7);
  EXPECT_EQ(rounding_divide_by_pot(std::numeric_limits<std::int32_t>::max(), 31), 1);
  EXPECT_EQ(rounding_divide_by_pot64(-(std::int64_t{3} << 40), 41), -2);
}

TEST(FixedPoint, QuantizeMultiplierIsExactForPowersOfTwo) {
  const QuantizedMultiplier half = quantize_multiplier(0.5);
  EXPECT_EQ(half.multiplier, kHalf);
  EXPECT_EQ(half.shift, 0);
  const QuantizedMultiplier three = quantize_multiplier(3.0);  // 0.75 * 2^2
  EXPECT_EQ(three.multiplier, 3 * (kHalf / 2));
  EXPECT_EQ(three.shift, 2);
  EXPECT_EQ(quantize_multiplier(0.0).multiplier, 0);
  EXPECT_EQ(quantize_multiplier(-1.0).multiplier, 0);
  EXPECT_EQ(quantize_multiplier(1e-12).multiplier, 0);  // below 2^-32
  // A mantissa that rounds up to 1.0 moves to the next exponent.
  const QuantizedMultiplier almost_one = quantize_multiplier(1.0 - 1e-12);
  EXPECT_EQ(almost_one.multiplier, kHalf);
  EXPECT_EQ(almost_one.shift, 1);
}

TEST(FixedPoint, MultiplyByQuantizedMultiplier) {
  EXPECT_EQ(multiply_by_quantized_multiplier(21, quantize_multiplier(0.5)), 11);    // 10.5
  EXPECT_EQ(multiply_by_quantized_multiplier(-21, quantize_multiplier(0.5)), -10);  // -10.5, toward +inf
  EXPECT_EQ(multiply_by_quantized_multiplier(100, quantize_multiplier(3.0)), 300);
  // gemmlowp's two roundings: 5 * 0.5 = 2.5 -> 3 in the high mul, then 3 / 2 = 1.5 -> 2 (not round(1.25)).
  EXPECT_EQ(multiply_by_quantized_multiplier(5, quantize_multiplier(0.25)), 2);
  EXPECT_EQ(multiply_by_quantized_multiplier(5 << 16, quantize_multiplier(0.25 / 65536.0)), 1);  // pre-shifted: one
  EXPECT_EQ(multiply_by_quantized_multiplier(1000, quantize_multiplier(0.001)), 1);
  // The left shift saturates (at INT32_MAX, which the Q0.31 half then halves) rather than overflowing.
  EXPECT_EQ(multiply_by_quantized_multiplier(1 << 30, quantize_multiplier(64.0)), 1 << 30);
}

// The tables' error over every Q.12 input, against double sigmoid/tanh
// (the true function, not the table's clamp, outside [-8, 8)).
TEST(ActivationLut, ExactPointsAndMaximumError) {
  EXPECT_EQ(sigmoid_q15(0), 16384);
  EXPECT_EQ(tanh_q15(0), 0);
  EXPECT_EQ(tanh_q15(4096), 24956);    // round(tanh(1) * 32768)
  EXPECT_EQ(sigmoid_q15(-32768), 11);  // round(sigmoid(-8) * 32768)
  double sig_err = 0.0;
  double tanh_err = 0.0;
  for (std::int32_t x = -32768; x < 32768; ++x) {
    const double v = x / 4096.0;
    sig_err = std::fmax(sig_err, std::fabs(sigmoid_q15(x) / 32768.0 - 1.0 / (1.0 + std::exp(-v))));
    tanh_err = std::fmax(tanh_err, std::fabs(tanh_q15(x) / 32768.0 - std::tanh(v)));
  }
  std::printf("[ lut ] 513 entries, step 1/32 on [-8, 8): max |error| sigmoid %.3g, tanh %.3g\n", sig_err, tanh_err);
  EXPECT_LT(sig_err, 5e-5);
  EXPECT_LT(tanh_err, 1.5e-4);
  EXPECT_EQ(sigmoid_q15(-1 << 20), sigmoid_q15(-32768));  // saturates outside the table
  EXPECT_EQ(tanh_q15(1 << 20), tanh_q15(32767));
}

}  // namespace
}  // namespace uno::nn
