// Integer-only requantisation: a real multiplier M is stored as a Q0.31
// mantissa and a power-of-two exponent, and acc * M is computed with
// gemmlowp's SaturatingRoundingDoublingHighMul and RoundingDivideByPOT
// semantics. Our own, header-only: no dependency, and the rounding of every
// step is specified right here, so the bits are the same on every
// architecture and in every SIMD kernel that mirrors it.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace uno::nn {

// round(a * b / 2^31) with gemmlowp's nudge (halves round toward +infinity),
// saturating the one overflowing case (INT32_MIN * INT32_MIN).
constexpr std::int32_t saturating_rounding_doubling_high_mul(std::int32_t a, std::int32_t b) {
  constexpr std::int32_t kMin = std::numeric_limits<std::int32_t>::min();
  if (a == kMin && b == kMin) return std::numeric_limits<std::int32_t>::max();
  const std::int64_t ab = static_cast<std::int64_t>(a) * b;
  const std::int64_t nudge = ab >= 0 ? (std::int64_t{1} << 30) : (1 - (std::int64_t{1} << 30));
  // Integer division truncates toward zero; the asymmetric nudge makes -1.5 -> -1 and 1.5 -> 2.
  return static_cast<std::int32_t>((ab + nudge) / (std::int64_t{1} << 31));
}

// round(x / 2^exponent), halves away from zero; exponent in [0, 31].
constexpr std::int32_t rounding_divide_by_pot(std::int32_t x, int exponent) {
  const auto mask = static_cast<std::int32_t>((std::uint32_t{1} << exponent) - 1u);
  const std::int32_t remainder = x & mask;
  const std::int32_t threshold = (mask >> 1) + (x < 0 ? 1 : 0);
  return (x >> exponent) + (remainder > threshold ? 1 : 0);
}

// The 64-bit twin, for products of two 16/32-bit quantities; exponent in [0, 62].
constexpr std::int64_t rounding_divide_by_pot64(std::int64_t x, int exponent) {
  const auto mask = static_cast<std::int64_t>((std::uint64_t{1} << exponent) - 1u);
  const std::int64_t remainder = x & mask;
  const std::int64_t threshold = (mask >> 1) + (x < 0 ? 1 : 0);
  return (x >> exponent) + (remainder > threshold ? 1 : 0);
}

// M = multiplier * 2^(shift - 31), multiplier in [2^30, 2^31) or 0.
struct QuantizedMultiplier {
  std::int32_t multiplier = 0;
  std::int32_t shift = 0;  // > 0: left shift before the high mul; < 0: right shift after it
};

// Exact and deterministic: frexp, a power-of-two scaling and round are all
// exact in IEEE double, so every platform derives the same integers.
inline QuantizedMultiplier quantize_multiplier(double real_multiplier) {
  if (!(real_multiplier > 0.0) || !std::isfinite(real_multiplier)) return {};
  int exponent = 0;
  const double mantissa = std::frexp(real_multiplier, &exponent);  // in [0.5, 1)
  auto q = static_cast<std::int64_t>(std::round(std::ldexp(mantissa, 31)));
  if (q == (std::int64_t{1} << 31)) {
    q /= 2;
    ++exponent;
  }
  if (exponent < -31) return {};     // below 2^-32: every int32 accumulator maps to 0
  if (exponent > 30) exponent = 30;  // saturates anyway; keeps the shift defined
  return {static_cast<std::int32_t>(q), exponent};
}

// round(x * M); the left shift saturates instead of overflowing.
constexpr std::int32_t multiply_by_quantized_multiplier(std::int32_t x, QuantizedMultiplier m) {
  const int left = m.shift > 0 ? m.shift : 0;
  const int right = m.shift > 0 ? 0 : -m.shift;
  std::int64_t shifted = static_cast<std::int64_t>(x) * (std::int64_t{1} << left);
  if (shifted > std::numeric_limits<std::int32_t>::max()) shifted = std::numeric_limits<std::int32_t>::max();
  if (shifted < std::numeric_limits<std::int32_t>::min()) shifted = std::numeric_limits<std::int32_t>::min();
  return rounding_divide_by_pot(saturating_rounding_doubling_high_mul(static_cast<std::int32_t>(shifted), m.multiplier),
                                right);
}

constexpr std::int32_t clamp_i32(std::int64_t v, std::int32_t lo, std::int32_t hi) {
  return static_cast<std::int32_t>(v < lo ? lo : (v > hi ? hi : v));
}

}  // namespace uno::nn
