// Elementary functions with the same bits on every platform.
//
// A replay must give the same trajectory on x86-64, aarch64 and armhf, but
// the C library's sin, cos, atan2, log and cbrt are not the same function
// everywhere: glibc picks FMA variants at run time on some x86-64 CPUs, is
// built with FMA on aarch64, and musl or newlib differ again in the last ulp.
// One ulp in a rotation angle or a RANSAC iteration count is enough to
// change a decision and, from there, the whole trajectory. These use only
// + - * / sqrt and floor, which IEEE 754 rounds correctly, so with
// -ffp-contract=off (uno's build flags) the results are identical
// everywhere. Accuracy is a few ulp (tests/core/test_det_math.cpp measures
// it against the C library); every argument is finite.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

namespace uno {

namespace det_detail {

// pi/2 split for Cody-Waite reduction (fdlibm's pio2_1 / pio2_1t): the high
// part has 33 significant bits, so k * kPio2Hi is exact for |k| < 2^20.
inline constexpr double kPio2Hi = 1.57079632673412561417e+00;
inline constexpr double kPio2Lo = 6.07710050650619224932e-11;
inline constexpr double kTwoOverPi = 6.36619772367581382433e-01;
// ln 2 split the same way (fdlibm's ln2_hi / ln2_lo): e * kLn2Hi is exact
// for every binary exponent e.
inline constexpr double kLn2Hi = 6.93147180369123816490e-01;
inline constexpr double kLn2Lo = 1.90821492927058770002e-10;
inline constexpr double kSqrtHalf = 0.70710678118654752440;

// Taylor series on |r| <= pi/4; the first omitted terms are below 1e-16.
inline double sin_kernel(double r) {
  const double r2 = r * r;
  double s = -1.0 / 1307674368000.0;  // -1/15!
  s = s * r2 + 1.0 / 6227020800.0;    // 1/13!
  s = s * r2 - 1.0 / 39916800.0;      // 1/11!
  s = s * r2 + 1.0 / 362880.0;        // 1/9!
  s = s * r2 - 1.0 / 5040.0;          // 1/7!
  s = s * r2 + 1.0 / 120.0;           // 1/5!
  s = s * r2 - 1.0 / 6.0;             // 1/3!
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

// 2 atanh(s) = log((1 + s) / (1 - s)) for |s| <= 0.18: the odd series
// 2 (s + s^3/3 + s^5/5 + ...); the terms left out are below 1e-18.
inline double two_atanh_kernel(double s) {
  constexpr int kLastOddPower = 23;
  const double s2 = s * s;
  double sum = 1.0 / kLastOddPower;
  for (int k = kLastOddPower - 2; k >= 1; k -= 2) sum = sum * s2 + 1.0 / k;
  return 2.0 * s * sum;
}

// atan(t) for |t| <= tan(pi/16) ~ 0.199: t - t^3/3 + t^5/5 - ...; the
// terms left out are below 1e-18.
inline double atan_kernel(double t) {
  constexpr int kLastTerm = 12;  // t^25 / 25
  const double t2 = t * t;
  double sum = 1.0 / (2 * kLastTerm + 1);  // (-1)^12 = +1
  for (int j = kLastTerm - 1; j >= 0; --j) sum = sum * t2 + (j % 2 == 0 ? 1.0 : -1.0) / (2 * j + 1);
  return t * sum;
}

// atan(x) for 0 <= x <= 1, by halving the angle twice
// (atan x = 2 atan(x / (1 + sqrt(1 + x^2)))) into the kernel's range.
inline double atan_unit(double x) {
  for (int halving = 0; halving < 2; ++halving) x = x / (1.0 + std::sqrt(1.0 + x * x));
  return 4.0 * atan_kernel(x);
}

}  // namespace det_detail

// sin and cos of x (radians, |x| < ~1e6) together.
inline void det_sincos(double x, double* sin_x, double* cos_x) {
  const double k = std::floor(x * det_detail::kTwoOverPi + 0.5);
  const double r = (x - k * det_detail::kPio2Hi) - k * det_detail::kPio2Lo;
  const double s = det_detail::sin_kernel(r);
  const double c = det_detail::cos_kernel(r);
  switch (static_cast<std::int64_t>(k) & 3) {
    case 0:
      *sin_x = s;
      *cos_x = c;
      break;
    case 1:
      *sin_x = c;
      *cos_x = -s;
      break;
    case 2:
      *sin_x = -s;
      *cos_x = -c;
      break;
    default:
      *sin_x = -c;
      *cos_x = s;
      break;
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

inline double det_tan(double x) {
  double s, c;
  det_sincos(x, &s, &c);
  return s / c;
}

// The angle of (x, y) in [-pi, pi], as std::atan2 (both zero: 0 or pi by
// the sign of x).
inline double det_atan2(double y, double x) {
  const double ay = std::abs(y), ax = std::abs(x);
  double angle;
  if (ay == 0.0 && ax == 0.0) {
    angle = 0.0;
  } else if (ay <= ax) {
    angle = det_detail::atan_unit(ay / ax);
  } else {
    angle = 0.5 * std::numbers::pi - det_detail::atan_unit(ax / ay);
  }
  if (std::signbit(x)) angle = std::numbers::pi - angle;
  return std::copysign(angle, y);
}

inline double det_atan(double x) { return det_atan2(x, 1.0); }

// acos of x in [-1, 1] (clamped), in [0, pi]: through atan2, which keeps
// the digits near +-1 that acos' own series would need care for.
inline double det_acos(double x) {
  if (x >= 1.0) return 0.0;
  if (x <= -1.0) return std::numbers::pi;
  return det_atan2(std::sqrt((1.0 - x) * (1.0 + x)), x);
}

// Natural log of x > 0 (0 gives -inf, a negative x or NaN gives NaN).
inline double det_log(double x) {
  if (!(x > 0.0)) return x == 0.0 ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::quiet_NaN();
  if (x == std::numeric_limits<double>::infinity()) return x;
  int exponent_bias = 0;
  if (x < std::numeric_limits<double>::min()) {  // subnormal: scale into the normal range (exact)
    x *= 0x1.0p54;
    exponent_bias = -54;
  }
  const auto bits = std::bit_cast<std::uint64_t>(x);
  int exponent = static_cast<int>((bits >> 52) & 0x7ff) - 1023 + exponent_bias;
  double m = std::bit_cast<double>((bits & 0x000fffffffffffffULL) | 0x3ff0000000000000ULL);  // [1, 2)
  if (m > 2.0 * det_detail::kSqrtHalf) {  // m in [sqrt(1/2), sqrt(2)): |s| below
    m *= 0.5;
    ++exponent;
  }
  const double log_m = det_detail::two_atanh_kernel((m - 1.0) / (m + 1.0));  // m - 1 is exact here
  const double e = static_cast<double>(exponent);
  return e * det_detail::kLn2Hi + (e * det_detail::kLn2Lo + log_m);
}

// e^x: x = k ln 2 + r with |r| <= ln 2 / 2 (Cody-Waite, exact k ln2_hi),
// Taylor series for e^r (terms left out below 1e-17), times 2^k exactly.
inline double det_exp(double x) {
  constexpr double kOverflowAbove = 709.78;  // e^709.78 ~ DBL_MAX
  constexpr double kUnderflowBelow = -745.2;
  if (x > kOverflowAbove) return std::numeric_limits<double>::infinity();
  if (x < kUnderflowBelow) return 0.0;
  constexpr double kInvLn2 = 1.44269504088896338700;
  const double k = std::floor(x * kInvLn2 + 0.5);
  const double r = (x - k * det_detail::kLn2Hi) - k * det_detail::kLn2Lo;
  constexpr int kLastTerm = 14;
  double sum = 1.0;
  for (int n = kLastTerm; n >= 1; --n) sum = 1.0 + sum * r / n;
  return std::ldexp(sum, static_cast<int>(k));
}

// log(1 + x) for x > -1, accurate for small x (where 1 + x would round).
inline double det_log1p(double x) {
  constexpr double kDirectBound = 0.25;  // s = x / (2 + x) stays below 0.18
  if (std::abs(x) > kDirectBound) return det_log(1.0 + x);
  return det_detail::two_atanh_kernel(x / (2.0 + x));
}

// Real cube root: a bit-level first guess (Kahan's: exponent / 3, 5% off)
// refined by Newton's method, which doubles the correct digits per step.
inline double det_cbrt(double x) {
  if (x == 0.0 || !std::isfinite(x)) return x;
  constexpr int kNewtonSteps = 5;  // 0.05 -> 3e-3 -> 1e-5 -> 2e-10 -> 1e-16 -> converged
  double a = std::abs(x);
  double scale = 1.0;
  if (a < std::numeric_limits<double>::min()) {  // subnormal: 2^54 in, 2^18 out
    a *= 0x1.0p54;
    scale = 0x1.0p-18;
  }
  constexpr std::uint64_t kKahanBias = 0x2a9f789300000000ULL;
  double y = std::bit_cast<double>(std::bit_cast<std::uint64_t>(a) / 3 + kKahanBias);
  for (int step = 0; step < kNewtonSteps; ++step) y -= (y * y * y - a) / (3.0 * y * y);
  return std::copysign(y * scale, x);
}

}  // namespace uno
