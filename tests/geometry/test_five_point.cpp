#include <gtest/gtest.h>

#include <algorithm>

#include <Eigen/SVD>

#include "geometry/five_point.hpp"
#include "geometry_scene.hpp"

namespace uno {
namespace {

struct FivePointCase {
  Vec3 x_ref[kFivePointSampleSize];
  Vec3 x_cur[kFivePointSampleSize];
  Mat3 E_true;  // unit Frobenius norm
};

FivePointCase random_case(test::SceneRng& rng) {
  FivePointCase c;
  const Mat3 R = rng.rotation(0.6);
  const Vec3 t = rng.unit_vector();
  int k = 0;
  while (k < kFivePointSampleSize) {
    const Vec3 X_ref = rng.uniform3(Vec3(-3, -3, 2), Vec3(3, 3, 10));
    const Vec3 X_cur = R * X_ref + t;
    if (X_cur.z() < 0.5) continue;
    c.x_ref[k] = X_ref / X_ref.z();
    c.x_cur[k] = X_cur / X_cur.z();
    ++k;
  }
  c.E_true = hat(t) * R;
  c.E_true /= c.E_true.norm();
  return c;
}

double distance_to_true(const Mat3& E, const Mat3& E_true) {
  return std::min((E - E_true).norm(), (E + E_true).norm());
}

TEST(FivePoint, TrueEssentialIsAmongTheSolutions) {
  test::SceneRng rng(42);
  constexpr int kTrials = 500;
  int total_solutions = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    const FivePointCase c = random_case(rng);
    Mat3 E[kFivePointMaxSolutions];
    const int count = solve_five_point(c.x_ref, c.x_cur, E);
    ASSERT_GE(count, 1) << "trial " << trial;
    ASSERT_LE(count, kFivePointMaxSolutions);
    total_solutions += count;
    double best = 1e9;
    for (int s = 0; s < count; ++s) best = std::min(best, distance_to_true(E[s], c.E_true));
    EXPECT_LT(best, 1e-9) << "trial " << trial;
  }
  // Complex roots pair up, so the real ones number 2, 4, ... 10 (about 4
  // on average); a solver finding only the true root would be suspicious.
  EXPECT_GT(total_solutions, 2 * kTrials);
}

TEST(FivePoint, EverySolutionIsAnEssentialMatrixThroughTheFivePoints) {
  test::SceneRng rng(7);
  for (int trial = 0; trial < 100; ++trial) {
    const FivePointCase c = random_case(rng);
    Mat3 E[kFivePointMaxSolutions];
    const int count = solve_five_point(c.x_ref, c.x_cur, E);
    for (int s = 0; s < count; ++s) {
      EXPECT_NEAR(E[s].norm(), 1.0, 1e-12);
      for (int k = 0; k < kFivePointSampleSize; ++k) EXPECT_NEAR(c.x_cur[k].dot(E[s] * c.x_ref[k]), 0.0, 1e-9);
      // Essential: singular values (s, s, 0).
      const Eigen::JacobiSVD<Mat3> svd(E[s]);
      EXPECT_NEAR(svd.singularValues()(0), svd.singularValues()(1), 1e-8);
      EXPECT_NEAR(svd.singularValues()(2), 0.0, 1e-8);
    }
  }
}

TEST(FivePoint, SidewaysAndForwardMotionAreSolved) {
  // The two motions a vehicle camera sees most; forward motion puts the
  // epipole inside the image.
  const Vec3 translations[] = {Vec3(1, 0, 0), Vec3(0, 0, 1), Vec3(0.02, -0.01, 1)};
  test::SceneRng rng(3);
  for (const Vec3& t_raw : translations) {
    const Vec3 t = t_raw.normalized();
    const Mat3 R = so3_exp(Vec3(0.01, -0.02, 0.005));
    FivePointCase c;
    for (int k = 0; k < kFivePointSampleSize; ++k) {
      const Vec3 X_ref = rng.uniform3(Vec3(-3, -2, 5), Vec3(3, 2, 15));
      c.x_ref[k] = X_ref / X_ref.z();
      const Vec3 X_cur = R * X_ref + t;
      c.x_cur[k] = X_cur / X_cur.z();
    }
    const Mat3 E_true = (hat(t) * R).normalized();
    Mat3 E[kFivePointMaxSolutions];
    const int count = solve_five_point(c.x_ref, c.x_cur, E);
    double best = 1e9;
    for (int s = 0; s < count; ++s) best = std::min(best, distance_to_true(E[s], E_true));
    EXPECT_LT(best, 1e-9) << t.transpose();
  }
}

}  // namespace
}  // namespace uno
