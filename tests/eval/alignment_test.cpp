#include <cmath>

#include <gtest/gtest.h>

#include "eval_test_util.hpp"

namespace uno {
namespace {

Sim3 known_sim3() {
  Sim3 s;
  s.R = so3_exp(Vec3(0.3, -1.1, 0.7));
  s.t = Vec3(4.0, -2.5, 10.0);
  s.scale = 2.7;
  return s;
}

// The estimate a monocular VO would report if ground truth = S * estimate.
Trajectory estimate_behind(const Trajectory& gt, const Sim3& S) {
  Trajectory est = gt;
  for (StampedPose& p : est) {
    p.T_world_cam.rotation() = S.R.transpose() * p.T_world_cam.rotation();
    p.T_world_cam.translation() = S.R.transpose() * (p.T_world_cam.translation() - S.t) / S.scale;
  }
  return est;
}

TEST(Umeyama, RecoversAKnownSim3AndAteIsZero) {
  const Trajectory gt = test::random_walk(21, 50, 0, kNsPerSecond);
  const Sim3 S = known_sim3();
  const PosePairs pairs = test::pairs_of(estimate_behind(gt, S), gt);
  const Result<AteStats> ate = compute_ate(pairs, /*with_scale=*/true);
  ASSERT_TRUE(ate.ok()) << ate.error().message;
  EXPECT_NEAR(ate->alignment.scale, S.scale, 1e-9);
  EXPECT_LT((ate->alignment.R - S.R).norm(), 1e-9);
  EXPECT_LT((ate->alignment.t - S.t).norm(), 1e-9);
  EXPECT_LT(ate->rmse_m, 1e-9);
  EXPECT_LT(ate->max_m, 1e-9);
  EXPECT_EQ(ate->pairs, 50u);
}

TEST(Umeyama, WithoutScaleRecoversARigidTransform) {
  const Trajectory gt = test::random_walk(22, 40, 0, kNsPerSecond);
  Sim3 S = known_sim3();
  S.scale = 1.0;
  const PosePairs pairs = test::pairs_of(estimate_behind(gt, S), gt);
  const Result<AteStats> ate = compute_ate(pairs, /*with_scale=*/false);
  ASSERT_TRUE(ate.ok());
  EXPECT_EQ(ate->alignment.scale, 1.0);
  EXPECT_LT((ate->alignment.R - S.R).norm(), 1e-9);
  EXPECT_LT(ate->rmse_m, 1e-9);
}

TEST(Umeyama, NoScaleLeavesAScaleErrorInTheAte) {
  const Trajectory gt = test::random_walk(23, 40, 0, kNsPerSecond);
  Sim3 S = known_sim3();
  S.scale = 1.5;
  const PosePairs pairs = test::pairs_of(estimate_behind(gt, S), gt);
  const Result<AteStats> se3 = compute_ate(pairs, false);
  const Result<AteStats> sim3 = compute_ate(pairs, true);
  ASSERT_TRUE(se3.ok() && sim3.ok());
  EXPECT_LT(sim3->rmse_m, 1e-9);
  EXPECT_GT(se3->rmse_m, 0.1);
}

TEST(Umeyama, MirroredPointsStillGiveAProperRotation) {
  // The best orthogonal map is a reflection; Umeyama's fix returns the best rotation.
  const std::vector<Vec3> src = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}, {-1, 0.5, 2}};
  std::vector<Vec3> dst;
  for (const Vec3& p : src) dst.emplace_back(p.x(), p.y(), -p.z());
  for (const bool with_scale : {true, false}) {
    const Result<Sim3> s = umeyama_alignment(src, dst, with_scale);
    ASSERT_TRUE(s.ok());
    EXPECT_NEAR(s->R.determinant(), 1.0, 1e-12);
    EXPECT_LT((s->R.transpose() * s->R - Mat3::Identity()).norm(), 1e-12);
  }
}

TEST(Umeyama, StraightLineIsAlignedUpToTheRollAboutIt) {
  std::vector<Vec3> src, dst;
  const Sim3 S = known_sim3();
  for (int i = 0; i < 20; ++i) {
    src.push_back(Vec3(0.5, -1, 2) + i * Vec3(1, 2, -0.5));
    dst.push_back(S.apply(src.back()));
  }
  const Result<Sim3> s = umeyama_alignment(src, dst, true);
  ASSERT_TRUE(s.ok()) << s.error().message;
  EXPECT_NEAR(s->scale, S.scale, 1e-9);
  EXPECT_NEAR(s->R.determinant(), 1.0, 1e-12);
  for (std::size_t i = 0; i < src.size(); ++i) EXPECT_LT((s->apply(src[i]) - dst[i]).norm(), 1e-9);
}

TEST(Umeyama, RejectsTooFewOrCoincidentPoints) {
  const std::vector<Vec3> two = {{0, 0, 0}, {1, 0, 0}};
  EXPECT_EQ(umeyama_alignment(two, two, true).error().code, ErrorCode::kInput);
  const std::vector<Vec3> same(5, Vec3(3, 4, 5));
  const std::vector<Vec3> spread = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  EXPECT_FALSE(umeyama_alignment(same, spread, true).ok());
  EXPECT_FALSE(umeyama_alignment(spread, same, false).ok());
  EXPECT_FALSE(umeyama_alignment(spread, two, true).ok());
  std::vector<Vec3> with_nan = spread;
  with_nan[2].y() = std::nan("");
  EXPECT_FALSE(umeyama_alignment(with_nan, spread, true).ok());
}

// Square in z = 0; the estimate lifts alternate corners by +-d (a saddle).
// The saddle is orthogonal to every rotation and shift of the square, so
// SE(3) leaves each corner d off; Sim(3) shrinks by s = 2 / (2 + d^2),
// leaving each corner d * sqrt(2 / (2 + d^2)) off.
TEST(Ate, KnownOffsetGivesHandComputedErrors) {
  constexpr double d = 0.1;
  PosePairs pairs;
  for (const auto& [x, y] : {std::pair{1.0, 1.0}, {-1.0, 1.0}, {-1.0, -1.0}, {1.0, -1.0}}) {
    pairs.t_ns.push_back(static_cast<TimeNs>(pairs.size()));
    pairs.gt.emplace_back(Mat3::Identity(), Vec3(x, y, 0));
    pairs.est.emplace_back(Mat3::Identity(), Vec3(x, y, d * x * y));
  }
  const Result<AteStats> se3 = compute_ate(pairs, false);
  ASSERT_TRUE(se3.ok());
  EXPECT_NEAR(se3->rmse_m, d, 1e-12);
  EXPECT_NEAR(se3->mean_m, d, 1e-12);
  EXPECT_NEAR(se3->median_m, d, 1e-12);
  EXPECT_NEAR(se3->max_m, d, 1e-12);
  EXPECT_LT((se3->alignment.R - Mat3::Identity()).norm(), 1e-12);

  const Result<AteStats> sim3 = compute_ate(pairs, true);
  ASSERT_TRUE(sim3.ok());
  EXPECT_NEAR(sim3->alignment.scale, 2.0 / (2.0 + d * d), 1e-12);
  EXPECT_NEAR(sim3->rmse_m, d * std::sqrt(2.0 / (2.0 + d * d)), 1e-12);
}

TEST(Ate, StatisticsOfUnevenErrors) {
  // Planar positions, errors normal to the plane with zero mean and no
  // correlation with the positions: the best SE(3) alignment is the
  // identity, so the statistics are those of the raw errors.
  PosePairs pairs;
  const std::vector<std::pair<Vec3, double>> points = {
      {{2, 0, 0}, 0.3}, {{-2, 0, 0}, 0.3}, {{0, 2, 0}, -0.3}, {{0, -2, 0}, -0.3}, {{0, 0, 0}, 0.0}};
  for (const auto& [p, dz] : points) {
    pairs.t_ns.push_back(0);
    pairs.gt.emplace_back(Mat3::Identity(), p);
    pairs.est.emplace_back(Mat3::Identity(), p + Vec3(0, 0, dz));
  }
  const Result<AteStats> ate = compute_ate(pairs, false);
  ASSERT_TRUE(ate.ok());
  EXPECT_NEAR(ate->max_m, 0.3, 1e-12);
  EXPECT_NEAR(ate->median_m, 0.3, 1e-12);
  EXPECT_NEAR(ate->mean_m, 4 * 0.3 / 5, 1e-12);
  EXPECT_NEAR(ate->rmse_m, std::sqrt(4 * 0.09 / 5), 1e-12);
}

TEST(Ate, NeedsThreePairs) {
  const Trajectory gt = test::random_walk(24, 2, 0, kNsPerSecond);
  const Result<AteStats> ate = compute_ate(test::pairs_of(gt, gt), true);
  ASSERT_FALSE(ate.ok());
  EXPECT_EQ(ate.error().code, ErrorCode::kInput);
  EXPECT_NE(ate.error().message.find("3"), std::string::npos);
}

TEST(Ate, SummaryLineFormat) {
  AteStats ate;
  ate.rmse_m = 0.0412341;
  ate.pairs = 51;
  ate.alignment.scale = 1.02341;
  EXPECT_EQ(ate_summary_line(ate, true), "ATE 0.041234 m rmse (Sim3, scale 1.0234, 51 poses)");
  ate.alignment.scale = 1.0;
  EXPECT_EQ(ate_summary_line(ate, false), "ATE 0.041234 m rmse (SE3, scale 1.0000, 51 poses)");
}

}  // namespace
}  // namespace uno
