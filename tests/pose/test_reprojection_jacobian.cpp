#include "pose/reprojection_jacobian.hpp"

#include <gtest/gtest.h>

#include "pose/robust_loss.hpp"
#include "pose_scene.hpp"

namespace uno {
namespace {

constexpr int kSamples = 200;
constexpr double kStep = 1e-6;          // central-difference step (m, rad)
constexpr double kJacobianTolerance = 1e-6;

Vec2 residual(const SE3& T_cam_world, const Vec3& p_world, const Vec2& xy_obs) {
  return project_normalized(T_cam_world * p_world) - xy_obs;
}

TEST(ReprojectionJacobian, PoseJacobianMatchesCentralDifferences) {
  Prng prng(11);
  for (int k = 0; k < kSamples; ++k) {
    const SE3 T = test::random_pose(prng);
    const Vec3 p_world = test::random_point_in_view(prng, T.inverse(), 0.5, 20.0);
    const Vec2 xy_obs = test::uniform_vec2(prng, -0.5, 0.5);
    Vec2 r;
    Mat26 J;
    ASSERT_TRUE(linearize_reprojection(T, p_world, xy_obs, &r, &J));
    EXPECT_LT((r - residual(T, p_world, xy_obs)).norm(), 1e-15);
    for (int j = 0; j < 6; ++j) {
      Vec6 xi = Vec6::Zero();
      xi(j) = kStep;
      const Vec2 numeric = (residual(SE3::exp(xi) * T, p_world, xy_obs) - residual(SE3::exp(-xi) * T, p_world, xy_obs)) /
                           (2.0 * kStep);
      EXPECT_LT((numeric - J.col(j)).norm(), kJacobianTolerance) << "sample " << k << " column " << j;
    }
  }
}

TEST(ReprojectionJacobian, PointJacobianMatchesCentralDifferences) {
  Prng prng(12);
  for (int k = 0; k < kSamples; ++k) {
    const SE3 T = test::random_pose(prng);
    const Vec3 p_world = test::random_point_in_view(prng, T.inverse(), 0.5, 20.0);
    const Mat23 J = reprojection_jacobian_point(T.rotation(), T * p_world);
    for (int j = 0; j < 3; ++j) {
      const Vec3 dp = Vec3::Unit(j) * kStep;
      const Vec2 numeric =
          (residual(T, p_world + dp, Vec2::Zero()) - residual(T, p_world - dp, Vec2::Zero())) / (2.0 * kStep);
      EXPECT_LT((numeric - J.col(j)).norm(), kJacobianTolerance) << "sample " << k << " column " << j;
    }
  }
}

TEST(ReprojectionJacobian, PointsBehindTheCameraAreNotLinearised) {
  Vec2 r(7, 7);
  Mat26 J = Mat26::Constant(7);
  EXPECT_FALSE(linearize_reprojection(SE3(), Vec3(0.1, 0.2, -3.0), Vec2::Zero(), &r, &J));
  EXPECT_FALSE(linearize_reprojection(SE3(), Vec3(0.1, 0.2, 0.0), Vec2::Zero(), &r, &J));
  EXPECT_EQ(r, Vec2(7, 7));  // outputs untouched
}

TEST(HuberLoss, WeightIsTheDerivativeOfTheCost) {
  const HuberLoss loss(0.01);
  for (const double s : {1e-6, 5e-5, 2e-4, 1e-2, 3.0}) {
    const double h = 1e-7 * s;
    const double numeric = (loss.cost(s + h) - loss.cost(s - h)) / (2.0 * h);
    EXPECT_NEAR(loss.weight(s), numeric, 1e-6) << "s = " << s;
  }
  EXPECT_DOUBLE_EQ(loss.cost(4e-5), 4e-5);           // quadratic inside delta
  EXPECT_DOUBLE_EQ(loss.cost(1.0), 2 * 0.01 - 1e-4);  // linear in |r| outside
}

}  // namespace
}  // namespace uno
