#include "nn/kernels/reference/activation_lut.hpp"

#include <array>

#include "nn/fixed_point.hpp"

namespace uno::nn {
namespace {

// exp(x) = exp(x / 64)^64; the Taylor series of the reduced argument
// (|x / 64| <= 1/4 for |x| <= 16) converges far below double precision.
constexpr double exp_series(double x) {
  const double y = x / 64.0;
  double term = 1.0;
  double sum = 1.0;
  for (int k = 1; k <= 18; ++k) {
    term *= y / k;
    sum += term;
  }
  for (int k = 0; k < 6; ++k) sum *= sum;
  return sum;
}

constexpr std::int32_t to_q15(double v) {
  const double scaled = v * 32768.0;
  const auto r = static_cast<std::int32_t>(scaled >= 0.0 ? scaled + 0.5 : scaled - 0.5);
  return r > 32767 ? 32767 : (r < -32768 ? -32768 : r);
}

template <bool kTanh>
constexpr std::array<std::int16_t, kLutSegments + 1> make_table() {
  std::array<std::int16_t, kLutSegments + 1> t{};
  for (int i = 0; i <= kLutSegments; ++i) {
    const double x = -8.0 + 16.0 * i / kLutSegments;
    const double v = kTanh ? 1.0 - 2.0 / (exp_series(2.0 * x) + 1.0) : 1.0 / (1.0 + exp_series(-x));
    t[static_cast<std::size_t>(i)] = static_cast<std::int16_t>(to_q15(v));
  }
  return t;
}

constexpr auto kSigmoidTable = make_table<false>();
constexpr auto kTanhTable = make_table<true>();

constexpr int kFracBits = 7;  // 65536 input codes over 512 segments: 128 codes each
static_assert((1 << (16 - kFracBits)) == kLutSegments);

std::int32_t interpolate(const std::array<std::int16_t, kLutSegments + 1>& table, std::int32_t x_q12) {
  const std::int32_t u = clamp_i32(x_q12, -32768, 32767) + 32768;
  const auto i = static_cast<std::size_t>(u >> kFracBits);
  const std::int32_t frac = u & ((1 << kFracBits) - 1);
  const std::int32_t lo = table[i];
  return lo + rounding_divide_by_pot((table[i + 1] - lo) * frac, kFracBits);
}

}  // namespace

std::int32_t sigmoid_q15(std::int32_t x_q12) { return interpolate(kSigmoidTable, x_q12); }
std::int32_t tanh_q15(std::int32_t x_q12) { return interpolate(kTanhTable, x_q12); }

}  // namespace uno::nn
