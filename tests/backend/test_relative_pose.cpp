// Pose-graph edges: SE(3) tangent tools and the residual's Jacobians against
// numeric differentiation, and windows held together by edges alone.
#include <memory>

#include <gtest/gtest.h>

#include "backend/bundle_adjuster.hpp"
#include "backend/relative_pose_residual.hpp"
#include "bundle_scene.hpp"

namespace uno {
namespace {

constexpr double kStep = 1e-6;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

SE3 random_se3(Prng& prng, double translation_m, double rotation_rad) {
  Vec6 xi;
  xi.head<3>() = translation_m * test::unit_vector(prng);
  xi.tail<3>() = rotation_rad * test::unit_vector(prng);
  return SE3::exp(xi);
}

// The true poses, all but the first (the gauge) moved by 5 cm and 2 deg.
std::vector<SE3> perturbed_start(const std::vector<SE3>& T_cam_world, Prng& prng) {
  std::vector<SE3> start = T_cam_world;
  for (std::size_t k = 1; k < start.size(); ++k) {
    start[k] = random_se3(prng, 0.05, 2.0 * std::numbers::pi / 180.0) * start[k];
  }
  return start;
}

TEST(SE3Tangent, LogInvertsExp) {
  Prng prng(71);
  for (int trial = 0; trial < 100; ++trial) {
    Vec6 xi;
    const double distance_m = prng.uniform_in(0.0, 3.0);
    xi.head<3>() = distance_m * test::unit_vector(prng);
    const double angle_rad = prng.uniform_in(trial < 10 ? 0.0 : 1e-4, trial < 10 ? 1e-6 : 3.0);
    xi.tail<3>() = angle_rad * test::unit_vector(prng);
    EXPECT_LE((se3_log(SE3::exp(xi)) - xi).norm(), 1e-9) << xi.transpose();
  }
}

TEST(RelativePoseResidual, JacobiansMatchNumeric) {
  Prng prng(72);
  for (int trial = 0; trial < 50; ++trial) {
    const SE3 T_i = random_se3(prng, 2.0, 1.0);
    const SE3 T_j = random_se3(prng, 0.5, 0.3) * T_i;
    // Measurement inconsistent with the poses by up to ~0.3 m / 0.5 rad (and ~0 in the first trials).
    const double m = trial < 5 ? 1e-9 : 1.0;
    const SE3 measured = random_se3(prng, 0.3 * m, 0.5 * m) * (T_j * T_i.inverse());
    const RelativePoseLinearization lin = linearize_relative_pose(T_i, T_j, measured);
    EXPECT_LE((lin.residual - relative_pose_residual(T_i, T_j, measured)).norm(), 1e-15);
    Mat6 J_i_num, J_j_num;
    for (int d = 0; d < 6; ++d) {
      const Vec6 e = kStep * Vec6::Unit(d);
      J_i_num.col(d) = (relative_pose_residual(SE3::exp(e) * T_i, T_j, measured) -
                        relative_pose_residual(SE3::exp(-e) * T_i, T_j, measured)) / (2 * kStep);
      J_j_num.col(d) = (relative_pose_residual(T_i, SE3::exp(e) * T_j, measured) -
                        relative_pose_residual(T_i, SE3::exp(-e) * T_j, measured)) / (2 * kStep);
    }
    EXPECT_LE((lin.J_i - J_i_num).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, J_i_num.cwiseAbs().maxCoeff()))
        << "trial " << trial << "\n" << lin.J_i << "\n" << J_i_num;
    EXPECT_LE((lin.J_j - J_j_num).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, J_j_num.cwiseAbs().maxCoeff()))
        << "trial " << trial << "\n" << lin.J_j << "\n" << J_j_num;
  }
}

// Consecutive and skip edges measured from the truth, poses perturbed by
// 5 cm / 2 deg: the edges alone (metric translation, so no scale gauge)
// pull the window back onto the truth.
void fill_edge_problem(const std::vector<SE3>& truth, const std::vector<SE3>& start, Prng* noise, BundleProblem* problem) {
  problem->clear();
  for (const SE3& T : start) ASSERT_TRUE(problem->add_keyframe({.T_cam_world = T}).ok());
  const int K = static_cast<int>(truth.size());
  for (int i = 0; i < K; ++i)
    for (int j = i + 1; j < std::min(K, i + 3); ++j) {
      SE3 measured = truth[at(j)] * truth[at(i)].inverse();
      if (noise != nullptr) measured = random_se3(*noise, 0.01, 0.01) * measured;
      RelativePoseEdge edge{.keyframe_i = i, .keyframe_j = j, .T_j_i = measured};
      edge.information.diagonal() << 1e4, 1e4, 1e4, 1e5, 1e5, 1e5;  // 1 cm, ~0.2 deg
      ASSERT_TRUE(problem->add_relative_pose_edge(edge).ok());
    }
  problem->set_scale_gauge({.keyframe_a = -1});
}

TEST(BundleAdjusterEdges, EdgesAloneRecoverTheConsistentPoses) {
  const test::BundleScene scene = test::make_bundle_scene(81);
  Prng prng(82);
  const std::vector<SE3> start = perturbed_start(scene.T_cam_world, prng);
  auto problem = std::make_unique<BundleProblem>();
  fill_edge_problem(scene.T_cam_world, start, nullptr, problem.get());
  const test::PoseError before = test::max_pose_error(*problem, scene.T_cam_world);
  const BundleReport report = BundleAdjuster().solve(*problem);
  ASSERT_TRUE(report.ok) << report.reason;
  EXPECT_TRUE(report.converged);
  const test::PoseError after = test::max_pose_error(*problem, scene.T_cam_world);
  std::printf("edges only: %d iterations, %.1f mm / %.3f rad -> %.2e m / %.2e rad, cost %.3e\n", report.iterations,
              1e3 * before.translation_m, before.rotation_rad, after.translation_m, after.rotation_rad, report.final_cost);
  EXPECT_LT(after.translation_m, 1e-9);
  EXPECT_LT(after.rotation_rad, 1e-9);
  EXPECT_LT(report.final_cost, 1e-15);
}

// Noisy (mutually inconsistent) edges: from the perturbed start and from the
// truth the solve reaches the same least-squares compromise.
TEST(BundleAdjusterEdges, InconsistentEdgesReachOneOptimum) {
  const test::BundleScene scene = test::make_bundle_scene(83);
  Prng prng(84);
  const std::vector<SE3> start = perturbed_start(scene.T_cam_world, prng);
  auto a = std::make_unique<BundleProblem>();
  auto b = std::make_unique<BundleProblem>();
  Prng noise_a(85), noise_b(85);
  fill_edge_problem(scene.T_cam_world, start, &noise_a, a.get());
  fill_edge_problem(scene.T_cam_world, scene.T_cam_world, &noise_b, b.get());
  BundleAdjusterOptions options;
  options.max_iterations = 30;
  options.function_tolerance = 1e-14;
  const BundleReport ra = BundleAdjuster(options).solve(*a);
  const BundleReport rb = BundleAdjuster(options).solve(*b);
  ASSERT_TRUE(ra.ok && rb.ok);
  EXPECT_GT(ra.final_cost, 1.0);  // the edges do disagree
  EXPECT_NEAR(ra.final_cost, rb.final_cost, 1e-9 * rb.final_cost);
  const test::PoseError diff = test::max_pose_error(*a, test::poses_of(*b));
  EXPECT_LT(diff.translation_m, 1e-7);
  EXPECT_LT(diff.rotation_rad, 1e-7);
  const test::PoseError to_truth = test::max_pose_error(*a, scene.T_cam_world);
  EXPECT_LT(to_truth.translation_m, 0.05);  // 1 cm edge noise, chained over the window
}

}  // namespace
}  // namespace uno
