// The synthetic sequences' own math (sin, cos: tests/core/det_math_test.cpp).
#include <cmath>

#include <gtest/gtest.h>

#include "synthetic/det_math.hpp"

namespace uno::synthetic {
namespace {

TEST(SyntheticMath, ApproxLog2IsExactAtPowersOfTwoAndClose) {
  for (int e = -40; e <= 40; ++e) EXPECT_EQ(approx_log2(std::ldexp(1.0, e)), e);
  for (double x = 1e-6; x < 1e6; x *= 1.37) EXPECT_NEAR(approx_log2(x), std::log2(x), 0.09) << x;
}

TEST(SyntheticMath, SmootherstepIsAMonotoneEaseWithFlatEnds) {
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
