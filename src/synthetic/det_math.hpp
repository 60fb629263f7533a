// Elementary functions with the same bits on every platform.
//
// The synthetic sequences pin hashes of rendered frames, so the trajectory
// must not depend on the C library: glibc, musl and newlib disagree in the
// last ulp of sin/cos on some arguments. These use only + - * / and floor
// (all correctly rounded in IEEE 754), so with -ffp-contract=off the results
// are identical everywhere. Accuracy is a few ulp, plenty for a trajectory.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>

namespace uno::synthetic {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr double kDegToRad = kPi / 180.0;

namespace detail {

// pi/2 split for Cody-Waite reduction (fdlibm's pio2_1 / pio2_1t): the high
// part has 33 significant bits, so k * kPio2Hi is exact for |k| < 2^20.
inline constexpr double kPio2Hi = 1.57079632673412561417e+00;
inline constexpr double kPio2Lo = 6.07710050650619224932e-11;
inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;

// Taylor series on |r| <= pi/4; the first omitted terms are below 1e-16.
inline double sin_kernel(double r) {
  const double r2 = r * r;
  const double p = 1.0 / 1307674368000.0;  // 1/15!
  double s = -p;
  s = s * r2 + 1.0 / 6227020800.0;   // 1/13!
  s = s * r2 - 1.0 / 39916800.0;     // 1/11!
  s = s * r2 + 1.0 / 362880.0;       // 1/9!
  s = s * r2 - 1.0 / 5040.0;         // 1/7!
  s = s * r2 + 1.0 / 120.0;          // 1/5!
  s = s * r2 - 1.0 / 6.0;            // 1/3!
  return r + r * r2 * s;
}

inline double cos_kernel(double r) {
  const double r2 = r * r;
  double c = 1.0 / 20922789888000.0;  // 1/16!
  c = c * r2 - 1.0 / 87178291200.0;   // 1/14!
  c = c * r2 + 1.0 / 479001600.0;     // 1/12!
  c = c * r2 - 1.0 / 3628800.0;       // 1/10!
  c = c * r2 + 1.0 / 40320.0;         // 1/8!
  c = c * r2 - 1.0 / 720.0;           // 1/6!
  c = c * r2 + 1.0 / 24.0;            // 1/4!
  c = c * r2 - 0.5;
  return 1.0 + r2 * c;
}

}  // namespace detail

// sin and cos of x (radians, |x| < ~1e6) together.
inline void det_sincos(double x, double* sin_x, double* cos_x) {
  const double k = std::floor(x * detail::kTwoOverPi + 0.5);
  const double r = (x - k * detail::kPio2Hi) - k * detail::kPio2Lo;
  const double s = detail::sin_kernel(r);
  const double c = detail::cos_kernel(r);
  switch (static_cast<std::int64_t>(k) & 3) {
    case 0: *sin_x = s; *cos_x = c; break;
    case 1: *sin_x = c; *cos_x = -s; break;
    case 2: *sin_x = -s; *cos_x = -c; break;
    default: *sin_x = -c; *cos_x = s; break;
  }
}

inline double det_sin(double x) {
  double s, c;
  det_sincos(x, &s, &c);
  return s;
}

inline double det_cos(double x) {
  double s, c;
  det_sincos(x, &s, &c);
  return c;
}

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
