// The platform-independent elementary functions behind the trajectories.
#include <cmath>

#include <gtest/gtest.h>

#include "synthetic/det_math.hpp"

namespace uno::synthetic {
namespace {

TEST(DetMath, SinCosMatchLibmToAFewUlp) {
  // Arguments as the trajectories use them: up to a few hundred radians.
  double worst = 0.0;
  for (int i = -200000; i <= 200000; ++i) {
    const double x = i * 1.7e-3;  // not a multiple of pi/2: exercises every quadrant and the reduction
    double s, c;
    det_sincos(x, &s, &c);
    worst = std::max({worst, std::abs(s - std::sin(x)), std::abs(c - std::cos(x))});
  }
  EXPECT_LT(worst, 4e-16);
}

TEST(DetMath, SinCosSpecialValues) {
  EXPECT_EQ(det_sin(0.0), 0.0);
  EXPECT_EQ(det_cos(0.0), 1.0);
  EXPECT_NEAR(det_sin(kPi / 2), 1.0, 1e-16);
  EXPECT_NEAR(det_cos(kPi), -1.0, 1e-16);
  EXPECT_NEAR(det_sin(-kPi / 6), -0.5, 1e-16);
  double s, c;
  det_sincos(123.456, &s, &c);
  EXPECT_NEAR(s * s + c * c, 1.0, 1e-15);
}

TEST(DetMath, ApproxLog2IsExactAtPowersOfTwoAndClose) {
  for (int e = -40; e <= 40; ++e) EXPECT_EQ(approx_log2(std::ldexp(1.0, e)), e);
  for (double x = 1e-6; x < 1e6; x *= 1.37) EXPECT_NEAR(approx_log2(x), std::log2(x), 0.09) << x;
}

TEST(DetMath, SmootherstepIsAMonotoneEaseWithFlatEnds) {
  EXPECT_EQ(smootherstep(-1.0), 0.0);
  EXPECT_EQ(smootherstep(0.0), 0.0);
  EXPECT_EQ(smootherstep(1.0), 1.0);
  EXPECT_EQ(smootherstep(2.0), 1.0);
  EXPECT_DOUBLE_EQ(smootherstep(0.5), 0.5);
  double previous = 0.0;
  for (double u = 0.01; u < 1.0; u += 0.01) {
    EXPECT_GT(smootherstep(u), previous);
    previous = smootherstep(u);
  }
  // Zero velocity at both ends: a walk that eases in and out stops smoothly.
  EXPECT_LT(smootherstep(1e-3), 1e-8);
  EXPECT_GT(smootherstep(1.0 - 1e-3), 1.0 - 1e-8);
}

}  // namespace
}  // namespace uno::synthetic
