// Affine depth priors: prior = (depth - B) / A with A in [0.3, 3], B in
// [-1, 1] m and 2 % noise; (A, B) recovered by the robust fit and by the
// bundle adjustment that refines them.
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "backend/affine_depth_fit.hpp"
#include "backend/bundle_adjuster.hpp"
#include "bundle_scene.hpp"
#include "support/allocation_counter.hpp"

namespace uno {
namespace {

constexpr double kPriorNoise = 0.02;
// B is an offset in metres: "within 2 %" is taken relative to the scene's
// depths (uniform in 3-10 m, mean 6.5 m), not to |B|, which may be ~0. With
// 2 % prior noise on ~20-150 points at 3-10 m the intercept's own standard
// error is several centimetres (it extrapolates from 3 m to 0), so 2 % of
// |B| would ask for more than the data hold.
constexpr double kMeanSceneDepth_m = 6.5;
constexpr double kShiftTolerance_m = 0.02 * kMeanSceneDepth_m;
constexpr int kPriorLandmarks = 70 * kMaxWindowKeyframes;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

struct AffineTruth {
  double A, B;
};

AffineTruth random_affine(Prng& prng) { return {prng.uniform_in(0.3, 3.0), prng.uniform_in(-1.0, 1.0)}; }  // braces: in order

double corrupted_prior(Prng& prng, double depth_m, const AffineTruth& t) {
  return (depth_m - t.B) / t.A * (1.0 + kPriorNoise * prng.gaussian());
}

TEST(AffineDepthFit, RecoversScaleAndShiftDespiteOutliers) {
  Prng prng(51);
  double worst_A = 0.0, worst_B = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const AffineTruth truth = random_affine(prng);
    std::vector<double> prior, depth;
    std::vector<int> inliers;
    for (int i = 0; i < 150; ++i) {
      const double d = prng.uniform_in(3.0, 10.0);
      prior.push_back(corrupted_prior(prng, d, truth));
      depth.push_back(d * (1.0 + 0.003 * prng.gaussian()));  // triangulated
      // Every 10th given point is a gross outlier (a mismatch the RANSAC let
      // through); every 7th is not given at all (sky: wildly off, ignored).
      if (i % 10 == 0) depth.back() *= prng.uniform_in(0.3, 3.0);
      if (i % 7 == 0) {
        depth.back() = 1000.0;
        continue;
      }
      inliers.push_back(i);
    }
    const AffineDepthFit fit = fit_affine_depth(prior, depth, inliers);
    ASSERT_TRUE(fit.ok) << fit.reason;
    const double err_A = std::abs(fit.affine_scale / truth.A - 1.0);
    const double err_B = std::abs(fit.affine_shift_m - truth.B);
    worst_A = std::max(worst_A, err_A);
    worst_B = std::max(worst_B, err_B);
    EXPECT_LT(err_A, 0.02) << "A " << truth.A << " B " << truth.B;
    EXPECT_LT(err_B, kShiftTolerance_m) << "A " << truth.A << " B " << truth.B;
    EXPECT_NEAR(fit.sigma_rel, kPriorNoise, 0.01);
    EXPECT_LE(fit.inliers, static_cast<int>(inliers.size()) - 10);  // most outliers flagged
  }
  std::printf("fit over 20 affine maps: worst |A/A_true - 1| %.4f, worst |B - B_true| %.4f m\n", worst_A, worst_B);
}

TEST(AffineDepthFit, RejectsDegenerateInput) {
  const std::vector<double> prior = {1, 1, 1, 1, 1}, depth = {2, 2, 2, 2, 2};
  const std::vector<int> all = {0, 1, 2, 3, 4};
  EXPECT_FALSE(fit_affine_depth(prior, depth, all).ok);  // priors do not vary
  EXPECT_FALSE(fit_affine_depth(prior, depth, std::vector<int>{0, 1}).ok);
  EXPECT_FALSE(fit_affine_depth(prior, depth, std::vector<int>{0, 1, 2, 7}).ok);
}

// The pipeline's order: fit (A, B) per keyframe on the BA's start depths,
// then refine poses, depths and (A, B) jointly.
TEST(BundleAdjusterAffinePrior, RecoversPerKeyframeScaleAndShift) {
  double sum_sq_A = 0.0, sum_sq_B = 0.0;
  int n_keyframes = 0;
  double worst_fit_A = 0.0, worst_A = 0.0, worst_B = 0.0, worst_vs_oracle_A = 0.0, worst_vs_oracle_B = 0.0;
  for (std::uint64_t seed = 61; seed <= 63; ++seed) {
    // 70 priors per keyframe: with 2 % prior noise the standard error of a
    // keyframe's A is ~0.8 % (~1.4 % with the ~150-landmark window's 21).
    const test::BundleScene scene = test::make_bundle_scene(seed, {.landmarks = kPriorLandmarks});
    Prng prng(seed * 7);
    std::vector<AffineTruth> truth;
    for (std::size_t k = 0; k < scene.T_cam_world.size(); ++k) truth.push_back(random_affine(prng));

    auto problem = std::make_unique<BundleProblem>();
    test::fill_perturbed_problem(scene, seed + 100, {}, problem.get());
    std::vector<double> prior(scene.landmarks.size()), start_depth(scene.landmarks.size());
    for (std::size_t l = 0; l < scene.landmarks.size(); ++l) {
      prior[l] = corrupted_prior(prng, scene.landmarks[l].depth_m, truth[static_cast<std::size_t>(scene.landmarks[l].host)]);
      start_depth[l] = 1.0 / problem->landmark(static_cast<int>(l)).inv_depth_per_m;
    }
    std::vector<double> true_depth;
    for (const auto& lm : scene.landmarks) true_depth.push_back(lm.depth_m);
    std::vector<AffineDepthFit> oracle;  // fit on the true depths: the prior noise's own limit
    for (int k = 0; k < problem->num_keyframes(); ++k) {
      std::vector<int> hosted;
      for (std::size_t l = 0; l < scene.landmarks.size(); ++l)
        if (scene.landmarks[l].host == k) hosted.push_back(static_cast<int>(l));
      const AffineDepthFit fit = fit_affine_depth(prior, start_depth, hosted);
      ASSERT_TRUE(fit.ok) << fit.reason;
      oracle.push_back(fit_affine_depth(prior, true_depth, hosted));
      BundleKeyframe& kf = problem->keyframe(k);
      kf.has_affine = true;
      kf.affine_scale = fit.affine_scale;
      kf.affine_shift_m = fit.affine_shift_m;
      worst_fit_A = std::max(worst_fit_A, std::abs(fit.affine_scale / truth[at(k)].A - 1.0));
    }
    for (int l = 0; l < problem->num_landmarks(); ++l) {
      BundleLandmark& lm = problem->landmark(l);
      lm.prior_depth = prior[static_cast<std::size_t>(l)];
      // 2 % depth noise is 2 % inverse-depth noise; weight relative to the
      // reprojection residuals (sigma = noise_norm, unit weight).
      const double sigma_inv_depth = kPriorNoise * lm.inv_depth_per_m;
      lm.prior_weight = (scene.noise_norm / sigma_inv_depth) * (scene.noise_norm / sigma_inv_depth);
    }
    BundleAdjusterOptions options;
    options.max_iterations = 20;
    const BundleReport report = BundleAdjuster(options).solve(*problem);
    ASSERT_TRUE(report.ok) << report.reason;
    EXPECT_TRUE(report.converged);
    for (int k = 0; k < problem->num_keyframes(); ++k) {
      const double err_A = std::abs(problem->keyframe(k).affine_scale / truth[at(k)].A - 1.0);
      const double err_B = std::abs(problem->keyframe(k).affine_shift_m - truth[at(k)].B);
      worst_A = std::max(worst_A, err_A);
      worst_B = std::max(worst_B, err_B);
      sum_sq_A += err_A * err_A;
      sum_sq_B += err_B * err_B;
      ++n_keyframes;
      // Per keyframe the prior noise and the triangulation (~2 % at 10 m
      // over these baselines) together leave ~1 % standard error in A: the
      // worst of 21 keyframes is held to 3.5 %, the RMS to the 2 % target.
      EXPECT_LT(err_A, 0.035) << "seed " << seed << " keyframe " << k;
      EXPECT_LT(err_B, 1.5 * kShiftTolerance_m) << "seed " << seed << " keyframe " << k;
      const double vs_oracle_A = std::abs(problem->keyframe(k).affine_scale / oracle[at(k)].affine_scale - 1.0);
      const double vs_oracle_B = std::abs(problem->keyframe(k).affine_shift_m - oracle[at(k)].affine_shift_m);
      worst_vs_oracle_A = std::max(worst_vs_oracle_A, vs_oracle_A);
      worst_vs_oracle_B = std::max(worst_vs_oracle_B, vs_oracle_B);
    }
    std::printf("seed %llu: %d iterations, converged %d\n", static_cast<unsigned long long>(seed), report.iterations,
                report.converged);
  }
  const double rms_A = std::sqrt(sum_sq_A / n_keyframes), rms_B = std::sqrt(sum_sq_B / n_keyframes);
  EXPECT_LT(rms_A, 0.02);
  EXPECT_LT(rms_B, kShiftTolerance_m);
  std::printf("affine prior: fit on start depths worst |dA|/A %.4f; after BA over %d keyframes |dA|/A RMS %.4f worst "
              "%.4f, |dB| RMS %.4f m worst %.4f m; BA vs fit on true depths worst %.4f / %.4f m\n",
              worst_fit_A, n_keyframes, rms_A, worst_A, rms_B, worst_B, worst_vs_oracle_A, worst_vs_oracle_B);
}

// The geometric term alone recovers a keyframe's affine map: the newest
// keyframe's (A, B) start 20 % / 0.3 m off and none of its landmarks has a
// depth-prior residual, so only the other keyframes' depths, carried into it
// by the poses, can correct them (exact priors: the truth is the optimum).
TEST(GeometricTerm, RecoversAKeyframesAffineMapFromTheOthers) {
  // Noise-free bearings: the truth is then the optimum (with noise, the
  // newest pose's forward translation, which trades against its B, moves).
  test::BundleSceneSpec spec;
  spec.noise_px = 0.0;
  const test::BundleScene scene = test::make_bundle_scene(31, spec);
  const double sigma_norm = 0.5 / 500.0;  // the weights' nominal pixel noise
  auto problem = std::make_unique<BundleProblem>();
  test::fill_true_problem(scene, problem.get());
  const int K = problem->num_keyframes();
  const AffineTruth truth{1.5, 0.2};  // every keyframe: prior = (depth - B) / A
  for (int k = 0; k < K; ++k) {
    BundleKeyframe& kf = problem->keyframe(k);
    kf.has_affine = true;
    kf.affine_scale = truth.A;
    kf.affine_shift_m = truth.B;
  }
  problem->keyframe(K - 1).affine_scale = 1.2 * truth.A;
  problem->keyframe(K - 1).affine_shift_m = truth.B + 0.3;
  for (int l = 0; l < problem->num_landmarks(); ++l) {
    BundleLandmark& lm = problem->landmark(l);
    if (lm.host_keyframe == K - 1) continue;
    lm.prior_depth = (scene.landmarks[at(l)].depth_m - truth.B) / truth.A;
    // Balanced as the pipeline does (window_bundle.cpp), for a 2 % prior.
    const double sigma_inv_depth = 0.02 * lm.inv_depth_per_m;
    lm.prior_weight = (sigma_norm / sigma_inv_depth) * (sigma_norm / sigma_inv_depth);
  }
  for (int o = 0; o < problem->num_observations(); ++o) {
    BundleObservation& ob = problem->observation(o);
    const auto& lm = scene.landmarks[at(ob.landmark)];
    const Vec3 p_world = scene.T_cam_world[at(lm.host)].inverse() *
                         (lm.depth_m * Vec3(lm.xy_host.x(), lm.xy_host.y(), 1.0));
    ob.prior_depth = ((scene.T_cam_world[at(ob.keyframe)] * p_world).z() - truth.B) / truth.A;
    ob.geometric_weight = (sigma_norm / 0.014) * (sigma_norm / 0.014);
  }
  BundleAdjusterOptions options;
  options.max_iterations = 30;
  options.function_tolerance = 1e-14;
  auto without = std::make_unique<BundleProblem>(*problem);
  for (int o = 0; o < without->num_observations(); ++o) without->observation(o).geometric_weight = 0.0;
  auto adjuster = std::make_unique<BundleAdjuster>(options);
  const std::size_t allocations_before = test::allocation_count();
  const BundleReport report = adjuster->solve(*problem);
  EXPECT_EQ(test::allocation_count(), allocations_before);  // no heap per solve, geometric term included
  ASSERT_TRUE(report.ok) << report.reason;
  EXPECT_LT(report.final_cost, report.initial_cost);
  std::printf("geometric: %d iterations, converged %d, A %.5f B %.5f\n", report.iterations, report.converged,
              problem->keyframe(K - 1).affine_scale, problem->keyframe(K - 1).affine_shift_m);
  EXPECT_LT(std::abs(problem->keyframe(K - 1).affine_scale / truth.A - 1.0), 1e-4);
  EXPECT_LT(std::abs(problem->keyframe(K - 1).affine_shift_m - truth.B), 1e-3);
  // Without the term nothing constrains that map: it stays where it started.
  ASSERT_TRUE(BundleAdjuster(options).solve(*without).ok);
  EXPECT_NEAR(without->keyframe(K - 1).affine_scale, 1.2 * truth.A, 1e-6);
}

}  // namespace
}  // namespace uno
