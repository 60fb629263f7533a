#include <gtest/gtest.h>

#include <set>
#include <vector>

#include "geometry/cheirality.hpp"
#include "geometry/essential.hpp"
#include "geometry/essential_ransac.hpp"
#include "geometry/essential_refinement.hpp"
#include "geometry/model_selection.hpp"
#include "geometry/ransac.hpp"
#include "geometry/rotation_fit.hpp"
#include "geometry_scene.hpp"

namespace uno {
namespace {

struct Points {
  std::vector<Vec3> ref, cur;
  std::vector<std::uint8_t> all;
};

Points homogeneous(const test::Scene& scene) {
  Points p;
  for (std::size_t i = 0; i < scene.xy_ref.size(); ++i) {
    p.ref.emplace_back(scene.xy_ref[i].x(), scene.xy_ref[i].y(), 1.0);
    p.cur.emplace_back(scene.xy_cur[i].x(), scene.xy_cur[i].y(), 1.0);
  }
  p.all.assign(p.ref.size(), 1);
  return p;
}

test::SceneSpec general_motion(std::uint64_t seed) {
  test::SceneSpec spec;
  spec.R_cur_ref = so3_exp(Vec3(0.03, -0.08, 0.02));
  spec.t_cur_ref = Vec3(0.5, 0.05, 0.25);
  spec.seed = seed;
  return spec;
}

TEST(Essential, SampsonErrorIsTheGeometricDistance) {
  // Sideways motion, no rotation: epipolar lines are the image rows, and a
  // vertical offset delta in the current point is a 4-D distance delta/sqrt(2).
  const Mat3 E = essential_from_pose(Mat3::Identity(), Vec3(1, 0, 0));
  const Vec3 x_ref(0.2, 0.1, 1.0);
  EXPECT_NEAR(essential_sampson_sq(E, x_ref, Vec3(-0.1, 0.1, 1.0)), 0.0, 1e-20);
  const double delta = 0.004;
  EXPECT_NEAR(essential_sampson_sq(E, x_ref, Vec3(-0.1, 0.1 + delta, 1.0)), delta * delta / 2.0, 1e-12);
  EXPECT_NEAR(essential_sampson_sq(-7.0 * E, x_ref, Vec3(-0.1, 0.1 + delta, 1.0)), delta * delta / 2.0, 1e-12);
}

TEST(Essential, DecompositionAndCheiralityRecoverThePose) {
  test::SceneRng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    test::SceneSpec spec;
    spec.R_cur_ref = rng.rotation(0.4);
    spec.t_cur_ref = rng.unit_vector();
    spec.points = 40;
    spec.depth_min_m = 3;
    spec.depth_max_m = 8;
    spec.half_width_norm = 0.8;
    spec.seed = 100 + trial;
    const Points p = homogeneous(test::make_scene(spec));
    const Mat3 E = -2.5 * essential_from_pose(spec.R_cur_ref, spec.t_cur_ref);
    const CheiralChoice choice = choose_essential_pose(E, p.ref, p.cur, p.all);
    EXPECT_EQ(choice.in_front, spec.points) << "trial " << trial;
    EXPECT_LT(test::rotation_error_deg(choice.pose.R_cur_ref, spec.R_cur_ref), 1e-7) << "trial " << trial;
    EXPECT_LT((choice.pose.t_cur_ref - spec.t_cur_ref).norm(), 1e-9) << "trial " << trial;
    // The other three decompositions put points behind a camera.
    int perfect = 0;
    for (const PoseCandidate& c : decompose_essential(E))
      perfect += count_in_front(c, p.ref, p.cur, p.all) == spec.points;
    EXPECT_EQ(perfect, 1) << "trial " << trial;
  }
}

TEST(EssentialRefinement, ConvergesFromAPerturbedPoseAndKeepsUnitTranslation) {
  test::SceneSpec spec = general_motion(21);
  spec.noise_px = 0.5;
  const Points p = homogeneous(test::make_scene(spec));
  PoseCandidate pose{spec.R_cur_ref * so3_exp(Vec3(0.004, -0.003, 0.002)),
                     (spec.t_cur_ref.normalized() + Vec3(0.03, -0.02, 0.01)).normalized()};
  const LmSummary summary = refine_essential_pose(p.ref, p.cur, p.all, pose);
  EXPECT_LT(summary.final_cost, 0.1 * summary.initial_cost);
  EXPECT_NEAR(pose.t_cur_ref.norm(), 1.0, 1e-12);
  EXPECT_LT(test::rotation_error_deg(pose.R_cur_ref, spec.R_cur_ref), 0.05);
  EXPECT_LT(test::direction_error_deg(pose.t_cur_ref, spec.t_cur_ref), 0.5);
  // At the optimum the mean squared Sampson distance is about the noise
  // variance: isotropic noise in 4-D projected on the one constraint normal.
  const double sigma = 0.5 / 500.0;
  EXPECT_NEAR(2.0 * summary.final_cost / spec.points, sigma * sigma, 0.3 * sigma * sigma);
}

TEST(EssentialRefinement, TangentBasisIsOrthonormal) {
  test::SceneRng rng(9);
  for (int k = 0; k < 100; ++k) {
    const Vec3 t = rng.unit_vector();
    Vec3 b1, b2;
    tangent_basis(t, b1, b2);
    EXPECT_NEAR(b1.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b2.norm(), 1.0, 1e-12);
    EXPECT_NEAR(b1.dot(t), 0.0, 1e-12);
    EXPECT_NEAR(b2.dot(t), 0.0, 1e-12);
    EXPECT_NEAR(b1.dot(b2), 0.0, 1e-12);
  }
}

TEST(Ransac, AdaptiveIterationsFollowTheStandardBound) {
  RansacParams params;
  params.max_iterations = 1000;
  params.min_iterations = 8;
  params.confidence = 0.99;
  // log(0.01) / log(1 - 0.5^5) = 145.05 -> 146
  EXPECT_EQ(adaptive_iterations(0.5, 5, params), 146);
  EXPECT_EQ(adaptive_iterations(1.0, 5, params), 8);      // clamped below
  EXPECT_EQ(adaptive_iterations(0.05, 5, params), 1000);  // clamped above
  EXPECT_EQ(adaptive_iterations(0.0, 5, params), 1000);
  EXPECT_LT(adaptive_iterations(0.7, 4, params), adaptive_iterations(0.7, 5, params));
}

TEST(Ransac, SamplesAreDistinctAndCoverTheRange) {
  Prng prng(77);
  std::set<int> seen;
  for (int draw = 0; draw < 2000; ++draw) {
    int sample[5];
    draw_sample(prng, 7, sample);
    for (int a = 0; a < 5; ++a) {
      ASSERT_GE(sample[a], 0);
      ASSERT_LT(sample[a], 7);
      seen.insert(sample[a]);
      for (int b = 0; b < a; ++b) ASSERT_NE(sample[a], sample[b]);
    }
  }
  EXPECT_EQ(seen.size(), 7u);
}

TEST(EssentialRansac, FindsTheModelAmongOutliersAndStopsEarly) {
  test::SceneSpec spec = general_motion(31);
  spec.noise_px = 0.5;
  spec.outlier_fraction = 0.3;
  const test::Scene scene = test::make_scene(spec);
  const Points p = homogeneous(scene);
  RansacParams params;
  params.threshold_sq = (1.0 / 500.0) * (1.0 / 500.0);
  params.max_iterations = 500;
  Prng prng(1);
  const EssentialHypothesis best = ransac_essential(p.ref, p.cur, params, prng);
  ASSERT_TRUE(best.valid());
  EXPECT_GT(best.score.inliers, 0.85 * scene.true_inliers());
  // 70 % inliers at 99.9 %: about 38 draws are enough; the loop must not run to the cap.
  EXPECT_LT(best.iterations, 100);
  std::vector<std::uint8_t> mask(p.ref.size());
  classify_essential(best.E, p.ref, p.cur, params.threshold_sq, mask);
  int false_inliers = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) false_inliers += mask[i] != 0 && scene.is_inlier[i] == 0;
  EXPECT_LE(false_inliers, 2);
}

TEST(RotationFit, RecoversTheRotationOfBearings) {
  test::SceneSpec spec;
  spec.R_cur_ref = so3_exp(Vec3(0.1, -0.05, 0.2));
  spec.t_cur_ref = Vec3::Zero();
  spec.points = 50;
  const Points p = homogeneous(test::make_scene(spec));
  Mat3 R;
  ASSERT_TRUE(fit_rotation(p.ref, p.cur, p.all, R));
  EXPECT_LT(test::rotation_error_deg(R, spec.R_cur_ref), 1e-9);
  std::vector<std::uint8_t> one(p.ref.size(), 0);
  one[3] = 1;
  EXPECT_FALSE(fit_rotation(p.ref, p.cur, one, R));
}

TEST(ModelSelection, GricPrefersTheModelThatFitsWithFewerParameters) {
  // Errors at the noise level for every model (a plane seen by a rotating
  // camera): the rotation, with 3 parameters, beats H (8), which beats E
  // (5 parameters but one more dimension of structure per point).
  const int n = 100;
  const double sigma = 1e-3;
  std::vector<double> e_err(n, 0.5 * sigma * sigma), h_err(n, sigma * sigma);
  const std::vector<std::uint8_t> use(n, 1);
  const GricScore e = compute_gric(kGricEssential, e_err, use, sigma);
  const GricScore h = compute_gric(kGricHomography, h_err, use, sigma);
  const GricScore r = compute_gric(kGricRotation, h_err, use, sigma);
  EXPECT_EQ(e.points, n);
  EXPECT_LT(h.score, e.score);
  EXPECT_LT(r.score, h.score);
  // Off-plane structure: a third of the points far from any homography.
  for (int i = 0; i < n / 3; ++i) h_err[i] = 100 * sigma * sigma;
  EXPECT_LT(compute_gric(kGricEssential, e_err, use, sigma).score,
            compute_gric(kGricHomography, h_err, use, sigma).score);
  // Points skipped by the mask do not count.
  std::vector<std::uint8_t> half(n, 0);
  for (int i = n / 2; i < n; ++i) half[i] = 1;
  EXPECT_EQ(compute_gric(kGricHomography, h_err, half, sigma).points, n / 2);
}

}  // namespace
}  // namespace uno
