// The platform-independent elementary functions (core/det_math.hpp): close
// to the C library's, and exact where the value is known. Their point is
// the same bits everywhere, which the golden replays check across
// architectures; here, that they are the functions they claim to be.
#include "core/det_math.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <gtest/gtest.h>

#include "core/prng.hpp"

namespace uno {
namespace {

constexpr int kSamples = 200000;
constexpr std::uint64_t kSeed = 20261218;

// |a - b| in units of b's last place.
double ulps(double a, double b) {
  if (a == b) return 0.0;
  const double b_abs = std::abs(b);
  const double ulp = std::nextafter(b_abs, std::numeric_limits<double>::infinity()) - b_abs;
  return std::abs(a - b) / ulp;
}

// x spread log-uniformly over [10^lo, 10^hi], either sign when signed.
double spread(Prng& prng, double lo_exp10, double hi_exp10, bool is_signed) {
  const double x = std::pow(10.0, prng.uniform_in(lo_exp10, hi_exp10));
  return is_signed && prng.uniform01() < 0.5 ? -x : x;
}

TEST(DetMath, SinCosMatchLibmToAFewUlp) {
  // Arguments as the trajectories use them: up to a few hundred radians.
  double worst = 0.0;
  for (int i = -kSamples; i <= kSamples; ++i) {
    const double x = i * 1.7e-3;  // not a multiple of pi/2: exercises every quadrant and the reduction
    double s, c;
    det_sincos(x, &s, &c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 4e-16);
}

TEST(DetMath, SinCosTanSpecialValues) {
  EXPECT_EQ(det_sin(0.0), 0.0);
  EXPECT_EQ(det_cos(0.0), 1.0);
  EXPECT_NEAR(det_sin(std::numbers::pi / 2), 1.0, 1e-16);
  EXPECT_NEAR(det_cos(std::numbers::pi), -1.0, 1e-16);
  EXPECT_NEAR(det_sin(-std::numbers::pi / 6), -0.5, 1e-16);
  EXPECT_NEAR(det_tan(std::numbers::pi / 4), 1.0, 4e-16);
  double s, c;
  det_sincos(123.456, &s, &c);
  EXPECT_NEAR(s * s + c * c, 1.0, 1e-15);
}

TEST(DetMath, Atan2MatchesLibmInEveryQuadrant) {
  Prng prng(kSeed);
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double y = spread(prng, -6, 6, true), x = spread(prng, -6, 6, true);
    worst = std::max(worst, ulps(det_atan2(y, x), std::atan2(y, x)));
  }
  EXPECT_LE(worst, 8.0);
  EXPECT_EQ(det_atan2(0.0, 1.0), 0.0);
  EXPECT_EQ(det_atan2(0.0, -1.0), std::numbers::pi);
  EXPECT_EQ(det_atan2(-0.0, -1.0), -std::numbers::pi);
  EXPECT_EQ(det_atan2(1.0, 0.0), std::numbers::pi / 2);
  EXPECT_EQ(det_atan2(-1.0, 0.0), -std::numbers::pi / 2);
  EXPECT_NEAR(det_atan2(1.0, 1.0), std::numbers::pi / 4, 2e-16);
  EXPECT_NEAR(det_atan(1e-9), 1e-9, 1e-25);  // the tiny angles a rotation's residual has
}

TEST(DetMath, AcosMatchesLibmAndClamps) {
  Prng prng(kSeed + 1);
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = prng.uniform_in(-1.0, 1.0);
    worst = std::max(worst, ulps(det_acos(x), std::acos(x)));
  }
  EXPECT_LE(worst, 8.0);
  EXPECT_EQ(det_acos(1.0), 0.0);
  EXPECT_EQ(det_acos(-1.0), std::numbers::pi);
  EXPECT_EQ(det_acos(1.0 + 1e-12), 0.0);  // rounding past the domain, as a dot product of unit vectors does
  EXPECT_NEAR(det_acos(0.5), std::numbers::pi / 3, 4e-16);
}

TEST(DetMath, LogAndLog1pMatchLibm) {
  Prng prng(kSeed + 2);
  double worst_log = 0.0, worst_log1p = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = spread(prng, -300, 300, false);
    worst_log = std::max(worst_log, ulps(det_log(x), std::log(x)));
    const double small = spread(prng, -12, 0, true) * 0.9;  // (-0.9, 0.9): both branches
    worst_log1p = std::max(worst_log1p, ulps(det_log1p(small), std::log1p(small)));
  }
  EXPECT_LE(worst_log, 4.0);
  EXPECT_LE(worst_log1p, 8.0);
  EXPECT_EQ(det_log(1.0), 0.0);
  EXPECT_NEAR(det_log(std::numbers::e), 1.0, 2e-16);
  EXPECT_NEAR(det_log(4.9e-324), std::log(4.9e-324), 1e-12);  // subnormal
  EXPECT_EQ(det_log(0.0), -std::numeric_limits<double>::infinity());
  EXPECT_TRUE(std::isnan(det_log(-1.0)));
  EXPECT_EQ(det_log1p(0.0), 0.0);
  EXPECT_NEAR(det_log1p(-1e-17), -1e-17, 1e-33);  // where log(1 + x) would read 0
}

TEST(DetMath, ExpMatchesLibmAndInvertsLog) {
  Prng prng(kSeed + 3);
  double worst = 0.0, worst_round_trip = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = prng.uniform_in(-700.0, 700.0);
    worst = std::max(worst, ulps(det_exp(x), std::exp(x)));
    const double y = spread(prng, -6, 6, false);
    worst_round_trip = std::max(worst_round_trip, std::abs(det_exp(det_log(y)) / y - 1.0));
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_LT(worst_round_trip, 1e-14);
  EXPECT_EQ(det_exp(0.0), 1.0);
  EXPECT_EQ(det_exp(1000.0), std::numeric_limits<double>::infinity());
  EXPECT_EQ(det_exp(-1000.0), 0.0);
}

TEST(DetMath, CbrtMatchesLibmWithSign) {
  Prng prng(kSeed + 4);
  double worst = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double x = spread(prng, -300, 300, true);
    worst = std::max(worst, ulps(det_cbrt(x), std::cbrt(x)));
  }
  EXPECT_LE(worst, 4.0);
  EXPECT_EQ(det_cbrt(-27.0), -3.0);
  EXPECT_EQ(det_cbrt(0.0), 0.0);
  EXPECT_NEAR(det_cbrt(1e-310), std::cbrt(1e-310), 1e-118);  // subnormal
}

TEST(DetMath, GaussianSamplesHaveUnitMoments) {
  Prng prng(kSeed + 5);
  double sum = 0.0, sum_sq = 0.0;
  for (int i = 0; i < kSamples; ++i) {
    const double g = prng.gaussian();
    sum += g;
    sum_sq += g * g;
  }
  const double mean = sum / kSamples;
  EXPECT_NEAR(mean, 0.0, 0.01);  // 4.5 standard errors
  EXPECT_NEAR(sum_sq / kSamples - mean * mean, 1.0, 0.015);
}

}  // namespace
}  // namespace uno
