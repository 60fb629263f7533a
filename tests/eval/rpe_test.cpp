#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "eval_test_util.hpp"

namespace uno {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

Mat3 rot_z(double angle_rad) { return so3_exp(Vec3(0, 0, angle_rad)); }

// Ground truth: 1 m steps along x, no rotation. Estimate: every step is
// 1.1 m forward and turns by theta about z (in its own frame).
PosePairs turning_estimate(int n, double theta_rad) {
  PosePairs pairs;
  SE3 est;
  const SE3 step(rot_z(theta_rad), Vec3(1.1, 0, 0));
  for (int i = 0; i < n; ++i) {
    pairs.t_ns.push_back(i * kNsPerSecond);
    pairs.gt.emplace_back(Mat3::Identity(), Vec3(i, 0, 0));
    pairs.est.push_back(est);
    est = est * step;
  }
  return pairs;
}

TEST(Rpe, OneFrameDeltaOnAHandComputedCase) {
  const double theta = 2.0 / kDegPerRad;
  const PosePairs pairs = turning_estimate(12, theta);
  // Every relative error is (Rz(theta), (0.1, 0, 0)).
  const Result<RpeStats> rpe = compute_rpe(pairs, 1, 1.0);
  ASSERT_TRUE(rpe.ok()) << rpe.error().message;
  EXPECT_EQ(rpe->pairs, 11u);
  EXPECT_NEAR(rpe->trans_rmse_m, 0.1, 1e-12);
  EXPECT_NEAR(rpe->rot_rmse_deg, 2.0, 1e-9);
  // The ATE scale multiplies the estimated motion: 2 * 1.1 - 1 = 1.2 m.
  const Result<RpeStats> scaled = compute_rpe(pairs, 1, 2.0);
  ASSERT_TRUE(scaled.ok());
  EXPECT_NEAR(scaled->trans_rmse_m, 1.2, 1e-12);
  EXPECT_NEAR(scaled->rot_rmse_deg, 2.0, 1e-9);
}

TEST(Rpe, TwoFrameDeltaOnAHandComputedCase) {
  const double theta = 2.0 / kDegPerRad;
  const PosePairs pairs = turning_estimate(12, theta);
  // Two steps: 1.1 * (1 + cos theta, sin theta, 0) against (2, 0, 0).
  const Vec3 error(1.1 * (1 + std::cos(theta)) - 2.0, 1.1 * std::sin(theta), 0);
  const Result<RpeStats> rpe = compute_rpe(pairs, 2, 1.0);
  ASSERT_TRUE(rpe.ok());
  EXPECT_EQ(rpe->pairs, 10u);
  EXPECT_EQ(rpe->delta_frames, 2);
  EXPECT_NEAR(rpe->trans_rmse_m, error.norm(), 1e-12);
  EXPECT_NEAR(rpe->rot_rmse_deg, 4.0, 1e-9);
}

TEST(Rpe, IsZeroForAnEstimateOffByAGlobalSim3) {
  const Trajectory gt = test::random_walk(31, 30, 0, kNsPerSecond);
  Trajectory est = gt;
  const Mat3 R = so3_exp(Vec3(0.2, 0.4, -0.9));
  for (StampedPose& p : est) {
    p.T_world_cam = SE3(R * p.T_world_cam.rotation(), R * p.T_world_cam.translation() * 0.5 + Vec3(1, 2, 3));
  }
  const Result<RpeStats> rpe = compute_rpe(test::pairs_of(est, gt), 3, 2.0);
  ASSERT_TRUE(rpe.ok());
  EXPECT_LT(rpe->trans_rmse_m, 1e-9);
  EXPECT_LT(rpe->rot_rmse_deg, 1e-6);
}

TEST(Rpe, RejectsBadDeltaAndTooFewPoses) {
  const PosePairs pairs = turning_estimate(4, 0.1);
  EXPECT_EQ(compute_rpe(pairs, 0, 1.0).error().code, ErrorCode::kUsage);
  EXPECT_EQ(compute_rpe(pairs, 4, 1.0).error().code, ErrorCode::kInput);
  EXPECT_TRUE(compute_rpe(pairs, 3, 1.0).ok());
  EXPECT_FALSE(compute_rpe(pairs, 1, 0.0).ok());
}

}  // namespace
}  // namespace uno
