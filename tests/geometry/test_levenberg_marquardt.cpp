// The shared LM / Gauss-Newton loop: its typed stopping reasons on problems
// whose answers are known.
#include <cmath>

#include <gtest/gtest.h>

#include "geometry/levenberg_marquardt.hpp"

namespace uno {
namespace {

// r = (x - 1, x - 5) on one unknown: the minimum is x = 3 with |r|^2 = 8.
struct TwoTargets {
  using State = double;
  static constexpr int kDim = 1;
  bool broken = false;  // a NaN gradient: every step is non-finite

  double linearize(double x, Eigen::Matrix<double, 1, 1>& JtJ, Eigen::Matrix<double, 1, 1>& Jtr) const {
    JtJ(0, 0) = 2.0;
    Jtr(0) = broken ? std::nan("") : (x - 1.0) + (x - 5.0);
    return cost(x);
  }
  double cost(double x) const { return (x - 1.0) * (x - 1.0) + (x - 5.0) * (x - 5.0); }
  double retract(double x, const Eigen::Matrix<double, 1, 1>& delta) const { return x + delta(0); }
};

TEST(LevenbergMarquardt, GaussNewtonSolvesALinearProblemThenStopsOnNoDescent) {
  LmOptions gauss_newton;
  gauss_newton.initial_lambda = 0.0;
  gauss_newton.min_relative_decrease = 0.0;
  double x = 10.0;
  const LmSummary s = minimize_lm(TwoTargets{}, x, gauss_newton);
  EXPECT_EQ(x, 3.0);
  EXPECT_EQ(s.accepted_steps, 1);
  EXPECT_EQ(s.iterations, 2);  // the second step is zero and gains nothing
  EXPECT_EQ(s.status, LmStatus::kNoDescent);
  EXPECT_EQ(s.final_cost, 8.0);
}

TEST(LevenbergMarquardt, DampedStepsConvergeOrHitTheIterationCap) {
  LmOptions coarse;
  coarse.min_relative_decrease = 1e-3;  // the second step gains ~1e-7 of the cost
  double x = 10.0;
  LmSummary s = minimize_lm(TwoTargets{}, x, coarse);
  EXPECT_NEAR(x, 3.0, 1e-6);
  EXPECT_EQ(s.status, LmStatus::kConverged);
  EXPECT_EQ(s.accepted_steps, 2);

  LmOptions one;
  one.max_iterations = 1;
  x = 10.0;
  s = minimize_lm(TwoTargets{}, x, one);
  EXPECT_EQ(s.status, LmStatus::kMaxIterations);
  EXPECT_EQ(s.iterations, 1);
}

TEST(LevenbergMarquardt, NonFiniteStepsAreReportedAndLeaveTheState) {
  TwoTargets broken;
  broken.broken = true;
  double x = 10.0;
  const LmSummary s = minimize_lm(broken, x, LmOptions{});
  EXPECT_EQ(s.status, LmStatus::kNonFiniteStep);
  EXPECT_EQ(x, 10.0);
  EXPECT_EQ(s.accepted_steps, 0);
}

}  // namespace
}  // namespace uno
