#include "pose/p3p.hpp"

#include <gtest/gtest.h>

#include "pose/polynomial_roots.hpp"
#include "pose_scene.hpp"

namespace uno {
namespace {

constexpr int kRandomConfigurations = 2000;
constexpr double kExactTolerance = 1e-9;

struct P3pCase {
  SE3 T_cam_world;
  Vec3 p_world[3];
  Vec3 bearing[3];
};

P3pCase random_case(Prng& prng) {
  P3pCase c;
  c.T_cam_world = test::random_pose(prng);
  const SE3 T_world_cam = c.T_cam_world.inverse();
  const double depth_min = prng.uniform_in(0.5, 5.0);
  const double depth_max = depth_min * prng.uniform_in(1.0, 4.0);
  for (int i = 0; i < 3; ++i) {
    c.p_world[i] = test::random_point_in_view(prng, T_world_cam, depth_min, depth_max);
    c.bearing[i] = (c.T_cam_world * c.p_world[i]).normalized();
  }
  return c;
}

// Pose difference scaled to the scene: rotation (Frobenius) and translation relative to the depth.
double pose_distance(const SE3& a, const SE3& b, double scene_scale_m) {
  const double dR = (a.rotation() - b.rotation()).norm();
  const double dt = (a.translation() - b.translation()).norm() / scene_scale_m;
  return std::max(dR, dt);
}

TEST(P3p, RecoversTheTruePoseOnRandomNoiseFreeConfigurations) {
  Prng prng(20240601);
  int worst_index = -1;
  double worst_distance = 0.0;
  for (int k = 0; k < kRandomConfigurations; ++k) {
    const P3pCase c = random_case(prng);
    SE3 solutions[kMaxP3pSolutions];
    const int n = solve_p3p(c.p_world, c.bearing, solutions);
    ASSERT_GE(n, 1) << "configuration " << k;
    ASSERT_LE(n, kMaxP3pSolutions);
    const double scale = (c.T_cam_world * c.p_world[0]).norm();
    double best = std::numeric_limits<double>::infinity();
    for (int s = 0; s < n; ++s) {
      best = std::min(best, pose_distance(solutions[s], c.T_cam_world, scale));
      // Every solution, true or not, must explain the three bearings.
      for (int i = 0; i < 3; ++i) {
        const Vec3 p_cam = solutions[s] * c.p_world[i];
        EXPECT_GT(p_cam.z() * c.bearing[i].z(), 0.0);
        EXPECT_NEAR(p_cam.normalized().dot(c.bearing[i]), 1.0, 1e-9) << "configuration " << k;
      }
      EXPECT_NEAR((solutions[s].rotation().transpose() * solutions[s].rotation() - Mat3::Identity()).norm(), 0.0,
                  1e-12);
    }
    if (best > worst_distance) {
      worst_distance = best;
      worst_index = k;
    }
  }
  EXPECT_LT(worst_distance, kExactTolerance) << "worst configuration " << worst_index;
}

TEST(P3p, AcceptsUnnormalisedBearings) {
  Prng prng(7);
  const P3pCase c = random_case(prng);
  Vec3 image_points[3];
  for (int i = 0; i < 3; ++i) image_points[i] = c.bearing[i] / c.bearing[i].z();  // (x, y, 1)
  SE3 solutions[kMaxP3pSolutions];
  const int n = solve_p3p(c.p_world, image_points, solutions);
  double best = std::numeric_limits<double>::infinity();
  for (int s = 0; s < n; ++s) best = std::min(best, pose_distance(solutions[s], c.T_cam_world, 5.0));
  EXPECT_LT(best, kExactTolerance);
}

TEST(P3p, CollinearWorldPointsGiveNoSolution) {
  const Vec3 p_world[3] = {Vec3(0, 0, 5), Vec3(1, 0, 5), Vec3(2.5, 0, 5)};
  Vec3 bearing[3];
  for (int i = 0; i < 3; ++i) bearing[i] = (p_world[i] + Vec3(0.1, 0.2, 0.0)).normalized();
  SE3 solutions[kMaxP3pSolutions];
  EXPECT_EQ(solve_p3p(p_world, bearing, solutions), 0);
}

TEST(P3p, CameraInThePlaneOfThePointsGivesNoSolution) {
  // All three bearings in the plane y = 0: depth along them is not recoverable.
  const Vec3 p_world[3] = {Vec3(-1, 0, 4), Vec3(0.5, 0, 6), Vec3(2, 0, 5)};
  const Vec3 bearing[3] = {p_world[0].normalized(), p_world[1].normalized(), p_world[2].normalized()};
  SE3 solutions[kMaxP3pSolutions];
  EXPECT_EQ(solve_p3p(p_world, bearing, solutions), 0);
}

TEST(P3p, ZeroBearingGivesNoSolution) {
  const Vec3 p_world[3] = {Vec3(-1, 0, 4), Vec3(0.5, 1, 6), Vec3(2, 0, 5)};
  const Vec3 bearing[3] = {p_world[0].normalized(), Vec3::Zero(), p_world[2].normalized()};
  SE3 solutions[kMaxP3pSolutions];
  EXPECT_EQ(solve_p3p(p_world, bearing, solutions), 0);
}

TEST(PolynomialRoots, CubicWithThreeRealRoots) {
  double roots[kMaxCubicRoots];
  // 2 (x - 1)(x + 2)(x - 3) = 2x^3 - 4x^2 - 10x + 12
  ASSERT_EQ(solve_cubic_real(2.0, -4.0, -10.0, 12.0, roots), 3);
  EXPECT_NEAR(roots[0], 3.0, 1e-14);  // by decreasing magnitude
  EXPECT_NEAR(roots[1], -2.0, 1e-14);
  EXPECT_NEAR(roots[2], 1.0, 1e-14);
}

TEST(PolynomialRoots, CubicWithOneRealRoot) {
  double roots[kMaxCubicRoots];
  // (x - 0.5)(x^2 + 1) = x^3 - 0.5x^2 + x - 0.5
  ASSERT_EQ(solve_cubic_real(1.0, -0.5, 1.0, -0.5, roots), 1);
  EXPECT_NEAR(roots[0], 0.5, 1e-15);
}

TEST(PolynomialRoots, VanishingLeadingCoefficientFallsBackToQuadratic) {
  double roots[kMaxCubicRoots];
  // x^2 - 5x + 6 with a cubic term far below rounding.
  ASSERT_EQ(solve_cubic_real(1e-300, 1.0, -5.0, 6.0, roots), 2);
  EXPECT_NEAR(roots[0], 3.0, 1e-14);
  EXPECT_NEAR(roots[1], 2.0, 1e-14);
  double quad[2];
  EXPECT_EQ(solve_quadratic_real(1.0, 0.0, 1.0, quad), 0);
}

}  // namespace
}  // namespace uno
