// Synthetic sliding windows (7 keyframes, ~150 landmarks, 0.5 px noise at
// f = 500 px): convergence from perturbed poses and depths, robustness to
// gross outliers, no heap use and bit-identical repeats.
#include <cstring>
#include <memory>

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "backend/bundle_adjuster.hpp"
#include "bundle_scene.hpp"

namespace uno {
namespace {

using test::BundleScene;

constexpr double kDeg = std::numbers::pi / 180.0;

BundleAdjusterOptions tight_options() {
  BundleAdjusterOptions o;
  o.max_iterations = 100;
  o.function_tolerance = 1e-15;
  return o;
}

// The optimum the data define: the adjustment started from the truth.
std::unique_ptr<BundleProblem> optimum_from_truth(const BundleScene& scene, const BundleAdjusterOptions& options) {
  auto problem = std::make_unique<BundleProblem>();
  test::fill_true_problem(scene, problem.get());
  BundleAdjuster adjuster(options);
  const BundleReport report = adjuster.solve(*problem);
  EXPECT_TRUE(report.ok && report.converged) << report.reason;
  return problem;
}

TEST(BundleAdjuster, ConvergesToTheNoiseFloorFromPerturbedPosesAndDepths) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const BundleScene scene = test::make_bundle_scene(seed);
    ASSERT_GE(scene.observations.size(), 500u);
    const auto optimum = optimum_from_truth(scene, tight_options());
    const test::PoseError floor = test::max_pose_error(*optimum, scene.T_cam_world);

    auto problem = std::make_unique<BundleProblem>();
    test::fill_perturbed_problem(scene, 100 + seed, {}, problem.get());
    const test::PoseError start = test::max_pose_error(*problem, scene.T_cam_world);
    EXPECT_GE(start.translation_m, 0.049);
    EXPECT_GE(start.rotation_rad, 1.99 * kDeg);

    BundleAdjuster adjuster;  // default: at most 10 iterations
    const BundleReport report = adjuster.solve(*problem);
    ASSERT_TRUE(report.ok) << report.reason;
    EXPECT_LE(report.iterations, 10);
    EXPECT_TRUE(report.converged);
    EXPECT_LE(report.final_cost, (1.0 + 1e-9) * BundleAdjuster().cost(*optimum));
    EXPECT_EQ(report.valid_observations, static_cast<int>(scene.observations.size()));
    EXPECT_GE(report.inlier_observations, 0.98 * report.valid_observations);  // 2 px threshold, 0.5 px noise

    // At the optimum: the remaining difference is far below the noise floor
    // (the optimum's own error against the truth).
    const test::PoseError to_optimum = test::max_pose_error(*problem, test::poses_of(*optimum));
    EXPECT_LT(to_optimum.translation_m, 1e-6) << "seed " << seed;
    EXPECT_LT(to_optimum.rotation_rad, 1e-6) << "seed " << seed;
    EXPECT_LT(to_optimum.translation_m, 0.01 * floor.translation_m);
    // Inverse depths likewise: the worst within 1 % of their noise floor
    // (the RMS relative error of the optimum's against the truth).
    double worst_to_optimum_rel = 0.0, floor_sq_sum = 0.0;
    for (int l = 0; l < problem->num_landmarks(); ++l) {
      const double optimum_inv_depth = optimum->landmark(l).inv_depth_per_m;
      const double true_inv_depth = scene.landmarks[static_cast<std::size_t>(l)].inv_depth_per_m;
      worst_to_optimum_rel = std::max(worst_to_optimum_rel,
                                      std::abs(problem->landmark(l).inv_depth_per_m - optimum_inv_depth) / optimum_inv_depth);
      floor_sq_sum += (optimum_inv_depth / true_inv_depth - 1.0) * (optimum_inv_depth / true_inv_depth - 1.0);
    }
    const double depth_floor_rel = std::sqrt(floor_sq_sum / problem->num_landmarks());
    EXPECT_LT(worst_to_optimum_rel, 0.01 * depth_floor_rel) << "seed " << seed;
    // The noise floor itself is millimetres and tenths of a degree at most.
    EXPECT_LT(floor.translation_m, 0.03);
    EXPECT_LT(floor.rotation_rad, 0.3 * kDeg);
    std::printf("seed %llu: %d iterations (%d accepted), cost %.3e -> %.3e, start %.1f mm / %.2f deg, "
                "after %.2e m / %.2e rad / %.1e depth from the optimum, optimum vs truth %.2f mm / %.4f deg / %.4f depth\n",
                static_cast<unsigned long long>(seed), report.iterations, report.accepted_steps, report.initial_cost,
                report.final_cost, 1e3 * start.translation_m, start.rotation_rad / kDeg, to_optimum.translation_m,
                to_optimum.rotation_rad, worst_to_optimum_rel, 1e3 * floor.translation_m, floor.rotation_rad / kDeg,
                depth_floor_rel);
  }
}

// Without the scale gauge term the window's scale would drift freely: check it holds.
TEST(BundleAdjuster, ScaleGaugeHoldsTheDistance) {
  const BundleScene scene = test::make_bundle_scene(7);
  auto problem = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 8, {}, problem.get());
  BundleAdjuster adjuster(tight_options());
  ASSERT_TRUE(adjuster.solve(*problem).ok);
  const double d = (problem->keyframe(1).T_cam_world.inverse().translation() -
                    problem->keyframe(0).T_cam_world.inverse().translation()).norm();
  EXPECT_NEAR(d, test::true_gauge_distance_m(scene), 1e-4);
  // Keyframe 0 is the pose gauge: untouched bit for bit.
  EXPECT_EQ(problem->keyframe(0).T_cam_world.matrix(), scene.T_cam_world[0].matrix());
}

// 10 % of the observations replaced by random image points: Huber keeps the
// poses near the clean optimum, a plain least-squares solve does not.
TEST(BundleAdjuster, HuberBoundsGrossOutliers) {
  const BundleScene clean = test::make_bundle_scene(21);
  BundleScene scene = clean;
  Prng prng(22);
  int outliers = 0;
  for (std::size_t o = 0; o < scene.observations.size(); o += 10, ++outliers)
    scene.observations[o].xy = test::uniform_vec2(prng, -0.6, 0.6);
  const auto optimum = optimum_from_truth(clean, tight_options());

  auto robust = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 23, {}, robust.get());
  BundleAdjusterOptions robust_options = tight_options();
  robust_options.max_iterations = 30;
  const BundleReport r = BundleAdjuster(robust_options).solve(*robust);
  ASSERT_TRUE(r.ok);
  const test::PoseError robust_err = test::max_pose_error(*robust, test::poses_of(*optimum));

  auto plain = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 23, {}, plain.get());
  BundleAdjusterOptions plain_options = robust_options;
  plain_options.huber_delta_norm = 1e3;  // every residual quadratic
  ASSERT_TRUE(BundleAdjuster(plain_options).solve(*plain).ok);
  const test::PoseError plain_err = test::max_pose_error(*plain, test::poses_of(*optimum));

  // The clean data's own noise floor: its optimum against the truth.
  const test::PoseError floor = test::max_pose_error(*optimum, clean.T_cam_world);
  std::printf("%d outliers of %zu: Huber %.2f mm / %.3f deg from the clean optimum, least squares %.2f mm / %.3f deg; "
              "inliers %d of %d; noise floor %.2f mm / %.3f deg\n",
              outliers, scene.observations.size(), 1e3 * robust_err.translation_m, robust_err.rotation_rad / kDeg,
              1e3 * plain_err.translation_m, plain_err.rotation_rad / kDeg, r.inlier_observations, r.valid_observations,
              1e3 * floor.translation_m, floor.rotation_rad / kDeg);
  // Bounded: within a few noise floors of the clean optimum (Huber's pull
  // from 10 % outliers; ~2.5 floors here, 24 mm against 9.5 mm).
  constexpr double kNoiseFloors = 3.0;
  EXPECT_LT(robust_err.translation_m, kNoiseFloors * floor.translation_m);
  EXPECT_LT(robust_err.rotation_rad, kNoiseFloors * floor.rotation_rad);
  EXPECT_GT(plain_err.translation_m, 3.0 * robust_err.translation_m);
  // The outliers (nearly all beyond 2 px) are the non-inliers.
  EXPECT_LE(r.inlier_observations, r.valid_observations - outliers * 9 / 10);
  EXPECT_GE(r.inlier_observations, r.valid_observations - outliers - r.valid_observations * 3 / 100);
}

TEST(BundleAdjuster, SolveDoesNotAllocate) {
  const BundleScene scene = test::make_bundle_scene(31);
  auto problem = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 32, {}, problem.get());
  auto adjuster = std::make_unique<BundleAdjuster>();
  const std::size_t before = test::allocation_count();
  const BundleReport report = adjuster->solve(*problem);
  const std::size_t after = test::allocation_count();
  ASSERT_TRUE(report.ok);
  EXPECT_GE(report.iterations, 3);
  EXPECT_EQ(after - before, 0u);
  // The counter sees allocations at all.
  auto probe = std::make_unique<int>(1);
  EXPECT_GT(test::allocation_count(), after);
}

// Every residual type and the slide: affine priors, pose edges, the
// scale gauge, dropping a keyframe, solving again.
TEST(BundleAdjuster, AllResidualTypesAndSlidingDoNotAllocate) {
  const BundleScene scene = test::make_bundle_scene(33);
  auto problem = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 34, {}, problem.get());
  for (int k = 0; k < problem->num_keyframes(); ++k) {
    problem->keyframe(k).has_affine = true;
    problem->keyframe(k).affine_scale = 0.9;
  }
  for (int l = 0; l < problem->num_landmarks(); ++l) {
    problem->landmark(l).prior_depth = scene.landmarks[static_cast<std::size_t>(l)].depth_m;
    problem->landmark(l).prior_weight = 0.1;
  }
  for (int i = 0; i + 1 < problem->num_keyframes(); ++i)
    ASSERT_TRUE(problem->add_relative_pose_edge({.keyframe_i = i, .keyframe_j = i + 1,
                                                 .T_j_i = scene.T_cam_world[static_cast<std::size_t>(i + 1)] *
                                                          scene.T_cam_world[static_cast<std::size_t>(i)].inverse()})
                    .ok());
  auto adjuster = std::make_unique<BundleAdjuster>();
  std::array<int, kMaxWindowLandmarks> remap{};
  const std::size_t before = test::allocation_count();
  const BundleReport first = adjuster->solve(*problem);
  problem->drop_oldest_keyframe(remap);
  const BundleReport second = adjuster->solve(*problem);
  const std::size_t after = test::allocation_count();
  ASSERT_TRUE(first.ok && second.ok);
  EXPECT_GE(first.iterations, 3);
  EXPECT_EQ(after - before, 0u);
}

TEST(BundleAdjuster, RepeatedSolvesAreBitIdentical) {
  const BundleScene scene = test::make_bundle_scene(41);
  auto a = std::make_unique<BundleProblem>();
  auto b = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 42, {}, a.get());
  test::fill_perturbed_problem(scene, 42, {}, b.get());
  BundleAdjuster adjuster;
  const BundleReport ra = adjuster.solve(*a);
  const BundleReport rb = BundleAdjuster().solve(*b);  // a fresh adjuster too
  ASSERT_TRUE(ra.ok && rb.ok);
  EXPECT_EQ(ra.iterations, rb.iterations);
  EXPECT_EQ(std::memcmp(&ra.final_cost, &rb.final_cost, sizeof(double)), 0);
  for (int k = 0; k < a->num_keyframes(); ++k)
    EXPECT_EQ(std::memcmp(a->keyframe(k).T_cam_world.matrix().data(), b->keyframe(k).T_cam_world.matrix().data(),
                          16 * sizeof(double)),
              0);
  for (int l = 0; l < a->num_landmarks(); ++l)
    EXPECT_EQ(std::memcmp(&a->landmark(l).inv_depth_per_m, &b->landmark(l).inv_depth_per_m, sizeof(double)), 0);
}

TEST(BundleAdjuster, RejectsInvalidSetups) {
  auto problem = std::make_unique<BundleProblem>();
  EXPECT_FALSE(BundleAdjuster().solve(*problem).ok);  // no keyframes
  ASSERT_TRUE(problem->add_keyframe({}).ok());
  BundleAdjusterOptions o;
  o.huber_delta_norm = 0.0;
  EXPECT_FALSE(BundleAdjuster(o).solve(*problem).ok);
  ASSERT_TRUE(problem->add_keyframe({}).ok());  // same centre as keyframe 0: no scale direction
  EXPECT_FALSE(BundleAdjuster().solve(*problem).ok);
}

}  // namespace
}  // namespace uno
