#include <gtest/gtest.h>

#include <cstring>
#include <string>
#include <vector>

#include "geometry/geometric_expert.hpp"
#include "geometry_scene.hpp"

namespace uno {
namespace {

constexpr double kFocalPx = 500.0;
// The noise floor of noisy_scene's data (0.5 px, 300 points, 30 %
// outliers): over 40 scenes x 3 RANSAC seeds per motion of kMotions the
// rotation error is 0.035-0.045 deg at the median, 0.07-0.18 deg at the
// 99th percentile and 0.22 deg at worst, and every seed reaches the same
// optimum (the error is the data's, not the search's).
constexpr double kRotationToleranceDeg = 0.25;

RelativePoseParams default_params() {
  RelativePoseParams params;
  params.inlier_threshold_norm = 1.0 / kFocalPx;
  return params;
}

struct Outcome {
  RelativePose pose;
  std::string reason;  // pose.reason only lives as long as its expert
  std::vector<std::uint8_t> mask;
};

Outcome solve(GeometricExpert& expert, const test::Scene& scene, std::uint64_t seed) {
  Outcome r;
  r.mask.assign(scene.xy_ref.size(), 0xAA);
  r.pose = expert.estimate(scene.xy_ref, scene.xy_cur, seed, r.mask);
  r.reason = r.pose.reason;
  r.pose.reason = nullptr;
  return r;
}

Outcome solve(const test::Scene& scene, std::uint64_t seed, const RelativePoseParams& params = default_params()) {
  GeometricExpert expert;
  EXPECT_TRUE(expert.configure(kMaxGeometryPoints, params).ok());
  return solve(expert, scene, seed);
}

struct MaskQuality {
  int true_positive = 0, false_positive = 0, inliers = 0;
};

MaskQuality compare_mask(const Outcome& r, const test::Scene& scene) {
  MaskQuality q;
  for (std::size_t i = 0; i < r.mask.size(); ++i) {
    EXPECT_LE(r.mask[i], 1);
    if (r.mask[i] == 0) continue;
    ++q.inliers;
    if (scene.is_inlier[i] != 0) {
      ++q.true_positive;
    } else {
      ++q.false_positive;
    }
  }
  return q;
}

test::SceneSpec noisy_scene(const Mat3& R, const Vec3& t, std::uint64_t seed) {
  test::SceneSpec spec;
  spec.points = 300;
  spec.outlier_fraction = 0.3;
  spec.noise_px = 0.5;
  spec.focal_px = kFocalPx;
  spec.R_cur_ref = R;
  spec.t_cur_ref = t;
  spec.seed = seed;
  return spec;
}

struct MotionCase {
  const char* name;
  Vec3 rotation_vector;
  Vec3 translation_m;
};

const MotionCase kMotions[] = {
    {"sideways", Vec3(0.02, -0.06, 0.01), Vec3(0.6, 0.05, 0.1)},
    {"forward", Vec3(-0.01, 0.03, 0.005), Vec3(0.05, -0.02, 1.0)},
    {"diagonal", Vec3(0.08, 0.05, -0.1), Vec3(-0.4, 0.3, 0.5)},
    {"turning_car", Vec3(0.0, 0.12, 0.0), Vec3(0.15, 0.0, 0.8)},
};

TEST(GeometricExpert, RecoversMotionWithThirtyPercentOutliersAndHalfPixelNoise) {
  for (const MotionCase& m : kMotions) {
    for (std::uint64_t scene_seed = 1; scene_seed <= 3; ++scene_seed) {
      SCOPED_TRACE(std::string(m.name) + " scene " + std::to_string(scene_seed));
      const test::Scene scene = test::make_scene(noisy_scene(so3_exp(m.rotation_vector), m.translation_m, scene_seed));
      const Outcome r = solve(scene, 1234);
      ASSERT_EQ(r.pose.model, RelativePoseModel::kEssential) << r.reason;
      EXPECT_EQ(r.pose.status, ExpertStatus::kPose);
      EXPECT_FALSE(r.pose.scale.has_value());  // geometry alone has no scale
      EXPECT_EQ(r.pose.points, static_cast<int>(scene.xy_ref.size()));
      EXPECT_LT(test::rotation_error_deg(r.pose.R_cur_ref, scene.R_cur_ref), kRotationToleranceDeg);
      EXPECT_LT(test::direction_error_deg(r.pose.t_cur_ref, scene.t_cur_ref), 1.0);
      EXPECT_NEAR(r.pose.t_cur_ref.norm(), 1.0, 1e-12);
      const MaskQuality q = compare_mask(r, scene);
      EXPECT_EQ(q.inliers, r.pose.inliers);
      EXPECT_GT(q.true_positive, 0.9 * scene.true_inliers());
      EXPECT_LE(q.false_positive, 3);
      EXPECT_FALSE(r.pose.planar);
      EXPECT_FALSE(r.pose.low_parallax);
      EXPECT_GT(r.pose.median_parallax_deg, 1.0);
      // Trust follows the inlier ratio (0.7 here) and the parallax.
      EXPECT_GT(r.pose.confidence, 0.3);
      EXPECT_LE(r.pose.confidence, static_cast<double>(r.pose.inliers) / scene.xy_ref.size());
    }
  }
}

void expect_identical(const Outcome& a, const Outcome& b) {
  EXPECT_EQ(a.pose.status, b.pose.status);
  EXPECT_EQ(a.pose.model, b.pose.model);
  EXPECT_EQ(0, std::memcmp(a.pose.R_cur_ref.data(), b.pose.R_cur_ref.data(), sizeof(double) * 9));
  EXPECT_EQ(0, std::memcmp(a.pose.t_cur_ref.data(), b.pose.t_cur_ref.data(), sizeof(double) * 3));
  EXPECT_EQ(0, std::memcmp(&a.pose.confidence, &b.pose.confidence, sizeof(double)));
  EXPECT_EQ(0, std::memcmp(&a.pose.median_parallax_deg, &b.pose.median_parallax_deg, sizeof(double)));
  EXPECT_EQ(a.pose.inliers, b.pose.inliers);
  EXPECT_EQ(a.pose.planar, b.pose.planar);
  EXPECT_EQ(a.pose.low_parallax, b.pose.low_parallax);
  EXPECT_EQ(a.reason, b.reason);
  EXPECT_EQ(a.mask, b.mask);
}

TEST(GeometricExpert, SameSeedGivesTheSameBits) {
  const test::Scene scene =
      test::make_scene(noisy_scene(so3_exp(kMotions[2].rotation_vector), kMotions[2].translation_m, 8));
  const test::Scene other =
      test::make_scene(noisy_scene(so3_exp(kMotions[0].rotation_vector), kMotions[0].translation_m, 9));
  GeometricExpert expert;
  ASSERT_TRUE(expert.configure(kMaxGeometryPoints, default_params()).ok());
  const Outcome first = solve(expert, scene, 99);
  // Repeated calls on one expert, interleaved with a different problem so
  // that no state leaks from one call into the next, and a fresh expert.
  for (int repeat = 0; repeat < 3; ++repeat) {
    const Outcome again = solve(expert, scene, 99);
    expect_identical(first, again);
    solve(expert, other, 5);
  }
  expect_identical(first, solve(scene, 99));

  // Another seed draws other samples but must still be right: at the
  // same optimum, which is within the noise floor of the truth.
  const Outcome reseeded = solve(expert, scene, 100);
  ASSERT_EQ(reseeded.pose.model, RelativePoseModel::kEssential);
  EXPECT_LT(test::rotation_error_deg(reseeded.pose.R_cur_ref, first.pose.R_cur_ref), 1e-3);
  EXPECT_LT(test::rotation_error_deg(reseeded.pose.R_cur_ref, scene.R_cur_ref), kRotationToleranceDeg);
  EXPECT_LT(test::direction_error_deg(reseeded.pose.t_cur_ref, scene.t_cur_ref), 1.0);
}

TEST(GeometricExpert, PureRotationIsRotationOnly) {
  const Mat3 R = so3_exp(Vec3(0.04, -0.09, 0.03));
  for (std::uint64_t scene_seed = 1; scene_seed <= 3; ++scene_seed) {
    SCOPED_TRACE("scene " + std::to_string(scene_seed));
    const test::Scene scene = test::make_scene(noisy_scene(R, Vec3::Zero(), scene_seed));
    const Outcome r = solve(scene, 7);
    ASSERT_EQ(r.pose.model, RelativePoseModel::kRotationOnly) << r.reason;
    EXPECT_EQ(r.pose.status, ExpertStatus::kRotationOnly);
    EXPECT_TRUE(r.pose.answered());
    EXPECT_LT(test::rotation_error_deg(r.pose.R_cur_ref, R), 0.05);
    EXPECT_EQ(r.pose.t_cur_ref, Vec3::Zero());
    EXPECT_TRUE(r.pose.low_parallax);
    EXPECT_TRUE(r.pose.planar);
    EXPECT_LT(r.pose.median_parallax_deg, 0.2);
    EXPECT_EQ(r.reason.rfind("rotation only", 0), 0u) << r.reason;
    const MaskQuality q = compare_mask(r, scene);
    EXPECT_GT(q.true_positive, 0.9 * scene.true_inliers());
    EXPECT_LE(q.false_positive, 3);
  }
}

TEST(GeometricExpert, TinyBaselineIsRotationOnly) {
  // 2 cm sideways at 4-12 m: rays meet at ~0.15 deg, far below 1 deg.
  const Mat3 R = so3_exp(Vec3(0.0, 0.05, 0.0));
  const test::Scene scene = test::make_scene(noisy_scene(R, Vec3(0.02, 0.0, 0.0), 4));
  const Outcome r = solve(scene, 3);
  ASSERT_EQ(r.pose.model, RelativePoseModel::kRotationOnly) << r.reason;
  EXPECT_TRUE(r.pose.low_parallax);
  EXPECT_LT(r.pose.median_parallax_deg, 1.0);
  EXPECT_LT(test::rotation_error_deg(r.pose.R_cur_ref, R), 0.2);
}

struct PlaneCase {
  const char* name;
  Vec3 normal;
  double distance_m;
  Vec3 rotation_vector;
  Vec3 translation_m;
  double off_plane_fraction;
};

test::Scene plane_scene(const PlaneCase& c, std::uint64_t seed) {
  test::SceneSpec spec = noisy_scene(so3_exp(c.rotation_vector), c.translation_m, seed);
  spec.planar = true;
  spec.plane_normal_ref = c.normal.normalized();
  spec.plane_distance_m = c.distance_m;
  spec.off_plane_fraction = c.off_plane_fraction;
  return test::make_scene(spec);
}

void expect_right_or_refused(const PlaneCase& c, RelativePoseModel expected, int& decided) {
  for (std::uint64_t scene_seed = 1; scene_seed <= 6; ++scene_seed) {
    SCOPED_TRACE(std::string(c.name) + " scene " + std::to_string(scene_seed));
    const test::Scene scene = plane_scene(c, scene_seed);
    const Outcome r = solve(scene, 11);
    if (r.pose.model == RelativePoseModel::kFailed) {
      EXPECT_EQ(r.pose.status, ExpertStatus::kAmbiguousPlane);
      EXPECT_NE(r.reason.find("two decompositions"), std::string::npos) << r.reason;
      continue;
    }
    ++decided;
    if (expected == RelativePoseModel::kHomography) {
      ASSERT_EQ(r.pose.model, RelativePoseModel::kHomography) << r.reason;
      EXPECT_TRUE(r.pose.planar);
    } else {
      ASSERT_TRUE(r.pose.model == RelativePoseModel::kHomography || r.pose.model == RelativePoseModel::kEssential)
          << r.reason;
    }
    EXPECT_FALSE(r.pose.low_parallax);
    // A plane constrains the pose less than a volume: twice the tolerance
    // on R (the best fit on the true inliers errs by up to 0.11 deg here).
    EXPECT_LT(test::rotation_error_deg(r.pose.R_cur_ref, scene.R_cur_ref), 0.2);
    EXPECT_LT(test::direction_error_deg(r.pose.t_cur_ref, scene.t_cur_ref), 1.0);
    const MaskQuality q = compare_mask(r, scene);
    EXPECT_GT(q.true_positive, 0.9 * (1.0 - c.off_plane_fraction) * scene.true_inliers());
    EXPECT_LE(q.false_positive, 3);
  }
}

TEST(GeometricExpert, PlanarSceneWithTranslationUsesTheHomography) {
  // A wall: the side of the plane the camera is on decides between the two
  // decompositions, where the points reach far enough across the image.
  // Where they do not, the expert must say so rather than guess: every
  // answer is right or an explicit ambiguity failure, and most are decided.
  const PlaneCase wall{"slanted_wall", Vec3(0.3, -0.2, 1.0), 6.0, Vec3(0.02, 0.06, -0.01), Vec3(0.9, 0.1, 0.4), 0.0};
  int decided = 0;
  expect_right_or_refused(wall, RelativePoseModel::kHomography, decided);
  EXPECT_GE(decided, 4);
}

TEST(GeometricExpert, DominantPlaneWithSomeStructureIsSolved) {
  // The ground ahead with a tenth of the points off it: their epipolar
  // support decides between the plane's two decompositions (or GRIC hands
  // the scene to the five-point model, which they make unambiguous).
  const PlaneCase ground{"ground_and_kerbs",    Vec3(0.0, 1.0, 0.4),  1.5,
                         Vec3(0.01, 0.02, 0.0), Vec3(0.05, 0.0, 0.6), 0.1};
  int decided = 0;
  expect_right_or_refused(ground, RelativePoseModel::kEssential, decided);
  EXPECT_GE(decided, 4);
}

TEST(GeometricExpert, AmbiguousPlaneFailsInsteadOfGuessing) {
  const PlaneCase ground{"ground", Vec3(0.0, 1.0, 0.4), 1.5, Vec3(0.01, 0.02, 0.0), Vec3(0.05, 0.0, 0.6), 0.0};
  const Outcome r = solve(plane_scene(ground, 1), 11);
  EXPECT_EQ(r.pose.model, RelativePoseModel::kFailed);
  EXPECT_EQ(r.pose.status, ExpertStatus::kAmbiguousPlane);
  EXPECT_FALSE(r.pose.answered());
  EXPECT_NE(r.reason.find("two decompositions"), std::string::npos) << r.reason;
  EXPECT_EQ(r.pose.confidence, 0.0);
  EXPECT_EQ(r.mask, std::vector<std::uint8_t>(r.mask.size(), 0));
}

TEST(GeometricExpert, TooFewPointsFailWithAReason) {
  const test::Scene scene =
      test::make_scene(noisy_scene(so3_exp(kMotions[0].rotation_vector), kMotions[0].translation_m, 1));
  const std::span<const Vec2> ref(scene.xy_ref.data(), 10);
  const std::span<const Vec2> cur(scene.xy_cur.data(), 10);
  GeometricExpert expert;
  ASSERT_TRUE(expert.configure(kMaxGeometryPoints, default_params()).ok());
  std::vector<std::uint8_t> mask(10, 1);
  const RelativePose pose = expert.estimate(ref, cur, 1, mask);
  EXPECT_EQ(pose.model, RelativePoseModel::kFailed);
  EXPECT_EQ(pose.status, ExpertStatus::kTooFewPoints);
  EXPECT_NE(std::string(pose.reason).find("too few points"), std::string::npos) << pose.reason;
  EXPECT_EQ(pose.confidence, 0.0);
  EXPECT_EQ(mask, std::vector<std::uint8_t>(10, 0));
}

TEST(GeometricExpert, AllOutliersFailWithAReason) {
  for (const int n : {300, 2048}) {
    test::SceneRng rng(n);
    std::vector<Vec2> ref(n), cur(n);
    for (int i = 0; i < n; ++i) {
      ref[i] = rng.uniform2(-0.6, 0.6);
      cur[i] = rng.uniform2(-0.6, 0.6);
    }
    GeometricExpert expert;
    ASSERT_TRUE(expert.configure(kMaxGeometryPoints, default_params()).ok());
    std::vector<std::uint8_t> mask(n, 1);
    const RelativePose pose = expert.estimate(ref, cur, 1, mask);
    EXPECT_EQ(pose.model, RelativePoseModel::kFailed) << n;
    EXPECT_EQ(pose.status, ExpertStatus::kTooFewInliers);
    EXPECT_NE(std::string(pose.reason).find("too few inliers"), std::string::npos) << pose.reason;
    EXPECT_EQ(pose.confidence, 0.0);
    EXPECT_EQ(mask, std::vector<std::uint8_t>(n, 0));
  }
}

TEST(GeometricExpert, BadInputsFailWithoutTouchingMemoryOutOfBounds) {
  const test::Scene scene =
      test::make_scene(noisy_scene(so3_exp(kMotions[0].rotation_vector), kMotions[0].translation_m, 1));
  GeometricExpert unconfigured;
  std::vector<std::uint8_t> mask(scene.xy_ref.size());
  EXPECT_EQ(unconfigured.estimate(scene.xy_ref, scene.xy_cur, 1, mask).model, RelativePoseModel::kFailed);
  EXPECT_EQ(unconfigured.estimate(scene.xy_ref, scene.xy_cur, 1, mask).status, ExpertStatus::kNotConfigured);

  GeometricExpert expert;
  ASSERT_TRUE(expert.configure(100, default_params()).ok());
  RelativePose pose = expert.estimate(scene.xy_ref, scene.xy_cur, 1, mask);  // 300 > 100
  EXPECT_EQ(pose.model, RelativePoseModel::kFailed);
  EXPECT_EQ(pose.status, ExpertStatus::kBadInput);
  EXPECT_NE(std::string(pose.reason).find("exceed"), std::string::npos) << pose.reason;

  const std::span<const Vec2> ref(scene.xy_ref.data(), 50);
  const std::span<const Vec2> cur(scene.xy_cur.data(), 49);
  pose = expert.estimate(ref, cur, 1, mask);
  EXPECT_EQ(pose.model, RelativePoseModel::kFailed);
  EXPECT_NE(std::string(pose.reason).find("counts differ"), std::string::npos) << pose.reason;

  std::vector<std::uint8_t> short_mask(10);
  pose = expert.estimate(ref, std::span<const Vec2>(scene.xy_cur.data(), 50), 1, short_mask);
  EXPECT_EQ(pose.model, RelativePoseModel::kFailed);

  std::vector<Vec2> with_nan(scene.xy_cur.begin(), scene.xy_cur.begin() + 50);
  with_nan[17].x() = std::numeric_limits<double>::quiet_NaN();
  pose = expert.estimate(ref, with_nan, 1, mask);
  EXPECT_EQ(pose.model, RelativePoseModel::kFailed);
  EXPECT_EQ(pose.status, ExpertStatus::kBadInput);
  EXPECT_NE(std::string(pose.reason).find("non-finite"), std::string::npos) << pose.reason;
}

TEST(GeometricExpert, ConfigureRejectsBadParameters) {
  GeometricExpert expert;
  EXPECT_FALSE(expert.configure(0, default_params()).ok());
  EXPECT_FALSE(expert.configure(kMaxGeometryPoints + 1, default_params()).ok());
  RelativePoseParams p = default_params();
  p.inlier_threshold_norm = 0;
  EXPECT_FALSE(expert.configure(100, p).ok());
  p = default_params();
  p.confidence = 1.0;
  EXPECT_FALSE(expert.configure(100, p).ok());
  p = default_params();
  p.min_inliers = 4;
  EXPECT_FALSE(expert.configure(100, p).ok());
  p = default_params();
  p.max_iterations = 0;
  EXPECT_FALSE(expert.configure(100, p).ok());
  EXPECT_TRUE(expert.configure(100, default_params()).ok());
  EXPECT_EQ(expert.capacity(), 100);
}

// Through the PoseExpert interface the expert gives the same answer, bit
// for bit, as estimate() with the edge's correspondences and seed, and the
// odometry's ExpertConfig lands in its parameters.
TEST(GeometricExpert, ProposeThroughTheInterfaceIsEstimate) {
  const test::Scene scene = test::make_scene(
      noisy_scene(so3_exp(kMotions[2].rotation_vector), kMotions[2].translation_m, 2));
  ExpertConfig config;
  config.max_points = kMaxGeometryPoints;
  config.inlier_threshold_norm = 1.0 / kFocalPx;
  config.min_inliers = 40;
  config.min_parallax_deg = 0.8;
  GeometricExpert geometric;
  PoseExpert& expert = geometric;
  ASSERT_TRUE(expert.configure(config).ok());
  EXPECT_EQ(geometric.params().min_inliers, 40);
  EXPECT_EQ(geometric.params().min_parallax_deg, 0.8);
  EXPECT_EQ(geometric.params().inlier_threshold_norm, 1.0 / kFocalPx);
  EXPECT_EQ(geometric.params().max_iterations, RelativePoseParams{}.max_iterations);

  ExpertInput edge;
  edge.xy_ref = scene.xy_ref;
  edge.xy_cur = scene.xy_cur;
  edge.seed = 99;
  Outcome proposed;
  proposed.mask.assign(scene.xy_ref.size(), 0xAA);
  proposed.pose = expert.propose(edge, proposed.mask);
  proposed.reason = proposed.pose.reason;
  RelativePoseParams params = default_params();
  params.min_inliers = 40;
  params.min_parallax_deg = 0.8;
  GeometricExpert direct;
  ASSERT_TRUE(direct.configure(kMaxGeometryPoints, params).ok());
  const Outcome estimated = solve(direct, scene, 99);
  ASSERT_EQ(proposed.pose.status, ExpertStatus::kPose) << proposed.reason;
  expect_identical(proposed, estimated);
}

TEST(GeometricExpert, ModelNamesAreStable) {
  EXPECT_STREQ(to_string(RelativePoseModel::kEssential), "essential");
  EXPECT_STREQ(to_string(RelativePoseModel::kHomography), "homography");
  EXPECT_STREQ(to_string(RelativePoseModel::kRotationOnly), "rotation-only");
  EXPECT_STREQ(to_string(RelativePoseModel::kFailed), "failed");
  EXPECT_STREQ(to_string(ExpertStatus::kPose), "pose");
  EXPECT_STREQ(to_string(ExpertStatus::kAmbiguousPlane), "ambiguous-plane");
  EXPECT_STREQ(to_string(ExpertStatus::kNoAnswer), "no-answer");
}

}  // namespace
}  // namespace uno
