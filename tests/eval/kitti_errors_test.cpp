#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "eval_test_util.hpp"

namespace uno {
namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;
constexpr int kFrames = 1001;
// Slightly over 1 m per frame, so that a segment of L metres ends exactly L
// frames later (the devkit wants the path to exceed L strictly).
constexpr double kStepM = 1.000001;

const Vec3 kOblique = Vec3(0.3, -0.1, 1.0).normalized();

// Straight ground truth, step_m per frame.
std::vector<SE3> straight_gt(int n, double step_m, const Vec3& direction = kOblique) {
  std::vector<SE3> gt;
  for (int i = 0; i < n; ++i) gt.emplace_back(Mat3::Identity(), i * step_m * direction);
  return gt;
}

PosePairs pairs_from(const std::vector<SE3>& est, const std::vector<SE3>& gt) {
  PosePairs pairs;
  for (std::size_t i = 0; i < gt.size(); ++i) pairs.t_ns.push_back(static_cast<TimeNs>(i) * kNsPerSecond);
  pairs.est = est;
  pairs.gt = gt;
  return pairs;
}

// Segments that fit in kFrames frames: starts 0, 10, ... up to 1000 - L.
int segments_of_length(int len_m) { return (kFrames - 1 - len_m) / 10 + 1; }

TEST(KittiErrors, OnePercentScaleErrorOnAStraightKilometre) {
  const std::vector<SE3> gt = straight_gt(kFrames, kStepM);
  std::vector<SE3> est = gt;
  for (SE3& T : est) T.translation() *= 1.01;
  const std::optional<KittiStats> kitti = compute_kitti_errors(pairs_from(est, gt));
  ASSERT_TRUE(kitti.has_value());
  // 91 + 81 + ... + 21 segments for 100 .. 800 m.
  EXPECT_EQ(kitti->segments, 448u);
  EXPECT_NEAR(kitti->t_err_percent, 1.0, 1e-5);
  EXPECT_NEAR(kitti->r_err_deg_per_100m, 0.0, 1e-9);
}

TEST(KittiErrors, SegmentEndsAtTheFirstFrameStrictlyBeyondTheLength) {
  // Exactly 1 m per frame along z (distances are then exact integers): a
  // 100 m segment needs 101 frames, as in the devkit.
  const std::vector<SE3> gt = straight_gt(kFrames, 1.0, Vec3::UnitZ());
  std::vector<SE3> est = gt;
  for (SE3& T : est) T.translation() *= 1.01;
  const std::optional<KittiStats> kitti = compute_kitti_errors(pairs_from(est, gt));
  ASSERT_TRUE(kitti.has_value());
  double sum = 0.0;
  int count = 0;
  for (int len = 100; len <= 800; len += 100) {
    const int n = (kFrames - 2 - len) / 10 + 1;  // starts f with f + len + 1 <= 1000
    sum += n * 0.01 * (len + 1) / len;
    count += n;
  }
  EXPECT_EQ(kitti->segments, static_cast<std::size_t>(count));
  EXPECT_NEAR(kitti->t_err_percent, 100.0 * sum / count, 1e-9);
}

// The estimate turns by omega per frame about the camera's y axis while
// ground truth drives straight. Over a segment of n = L frames:
//   rotation error = L * omega, so r_err = omega per metre;
//   translation error = |L * step * e_z - step * sum_{m<L} Ry(m omega) e_z|,
// with the sum in closed form (Dirichlet kernel).
TEST(KittiErrors, ConstantYawDrift) {
  const double omega_rad = 0.01 / kDegPerRad;  // 0.01 deg per frame (~metre)
  std::vector<SE3> gt, est;
  SE3 T;
  const SE3 step(so3_exp(Vec3(0, omega_rad, 0)), Vec3(0, 0, kStepM));
  for (int i = 0; i < kFrames; ++i) {
    gt.emplace_back(Mat3::Identity(), Vec3(0, 0, i * kStepM));
    est.push_back(T);
    T = T * step;
  }
  const std::optional<KittiStats> kitti = compute_kitti_errors(pairs_from(est, gt));
  ASSERT_TRUE(kitti.has_value());
  EXPECT_EQ(kitti->segments, 448u);
  EXPECT_NEAR(kitti->r_err_deg_per_100m, 1.0, 1e-8);

  double sum_t_err = 0.0;
  for (int len = 100; len <= 800; len += 100) {
    const double n = len;
    const double kernel = std::sin(n * omega_rad / 2) / std::sin(omega_rad / 2);
    const double sum_sin = kernel * std::sin((n - 1) * omega_rad / 2);
    const double sum_cos = kernel * std::cos((n - 1) * omega_rad / 2);
    const double t_err_m = kStepM * std::hypot(sum_sin, n - sum_cos);
    sum_t_err += segments_of_length(len) * t_err_m / len;
  }
  EXPECT_NEAR(kitti->t_err_percent, 100.0 * sum_t_err / 448.0, 1e-8);
  EXPECT_GT(kitti->t_err_percent, 1.0);  // a real error, not a vacuous zero
}

TEST(KittiErrors, NoSegmentOnASixtyMetrePath) {
  const std::vector<SE3> gt = straight_gt(61, 1.0);
  EXPECT_FALSE(compute_kitti_errors(pairs_from(gt, gt)).has_value());
}

TEST(KittiErrors, ExactEstimateHasZeroError) {
  const std::vector<SE3> gt = straight_gt(kFrames, kStepM);
  const std::optional<KittiStats> kitti = compute_kitti_errors(pairs_from(gt, gt));
  ASSERT_TRUE(kitti.has_value());
  EXPECT_NEAR(kitti->t_err_percent, 0.0, 1e-9);
  EXPECT_NEAR(kitti->r_err_deg_per_100m, 0.0, 1e-9);
}

}  // namespace
}  // namespace uno
