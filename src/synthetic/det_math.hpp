// The renderer's and the trajectories' math, the same bits on every
// platform: the synthetic sequences pin hashes of rendered frames, so
// nothing here may depend on the C library (core/det_math.hpp says why).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/det_math.hpp"

namespace uno::synthetic {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kDegToRad = kPi / 180.0;

// Piecewise-linear log2 of a positive normal x (exact at powers of two,
// error < 0.09): good enough to pick a mip level. Read from the IEEE bits,
// which is exact everywhere and avoids a libm call per pixel.
inline double approx_log2(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const int exponent = static_cast<int>((bits >> 52) & 0x7ff) - 1023;
  const double mantissa = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // [1, 2)
  return static_cast<double>(exponent) + (mantissa - 1.0);
}

// Smooth ease from 0 to 1 with zero first and second derivatives at the ends.
inline double smootherstep(double u) {
  if (u <= 0.0) return 0.0;
  if (u >= 1.0) return 1.0;
  return u * u * u * (u * (u * 6.0 - 15.0) + 10.0);
}

}  // namespace uno::synthetic
