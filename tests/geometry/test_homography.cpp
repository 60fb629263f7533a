#include <gtest/gtest.h>

#include <vector>

#include "geometry/homography.hpp"
#include "geometry/homography_decomposition.hpp"
#include "geometry/homography_refinement.hpp"
#include "geometry/planar_pose.hpp"
#include "geometry_scene.hpp"

namespace uno {
namespace {

Vec3 homogeneous(const Vec2& p) { return Vec3(p.x(), p.y(), 1.0); }

// H up to sign and scale: compare unit-norm versions.
double projective_distance(const Mat3& A, const Mat3& B) {
  const Mat3 a = A / A.norm();
  const Mat3 b = B / B.norm();
  return std::min((a - b).norm(), (a + b).norm());
}

struct PlaneCase {
  Mat3 R;
  Vec3 t;
  Vec3 n;
  double d;
  Mat3 H() const { return R + t * n.transpose() / d; }
};

PlaneCase random_plane_case(test::SceneRng& rng) {
  PlaneCase c;
  c.R = rng.rotation(0.3);
  c.t = rng.unit_vector();
  c.t *= rng.uniform(0.2, 1.5);
  c.n = rng.uniform2(-0.5, 0.5).homogeneous().normalized();
  c.d = rng.uniform(3, 10);
  return c;
}

std::vector<Vec3> points_on_plane(const PlaneCase& c, test::SceneRng& rng, int count, std::vector<Vec3>& x_cur) {
  std::vector<Vec3> x_ref;
  while (static_cast<int>(x_ref.size()) < count) {
    const Vec3 ray = rng.uniform2(-0.6, 0.6).homogeneous();
    const double depth = c.d / c.n.dot(ray);
    const Vec3 X_cur = c.R * (depth * ray) + c.t;
    if (depth <= 0 || X_cur.z() <= 0.1) continue;
    x_ref.push_back(ray);
    x_cur.push_back(X_cur / X_cur.z());
  }
  return x_ref;
}

TEST(Homography, FourPointSolverIsExact) {
  test::SceneRng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const PlaneCase c = random_plane_case(rng);
    std::vector<Vec3> cur;
    const std::vector<Vec3> ref = points_on_plane(c, rng, kHomographySampleSize, cur);
    Vec3 r[kHomographySampleSize], k[kHomographySampleSize];
    std::copy(ref.begin(), ref.end(), r);
    std::copy(cur.begin(), cur.end(), k);
    Mat3 H;
    ASSERT_TRUE(solve_homography_4pt(r, k, H));
    EXPECT_NEAR(H.norm(), 1.0, 1e-12);
    EXPECT_LT(projective_distance(H, c.H()), 1e-9) << "trial " << trial;
  }
}

TEST(Homography, FourPointSolverRejectsCollinearSamples) {
  Vec3 r[kHomographySampleSize] = {Vec3(0, 0, 1), Vec3(0.1, 0.1, 1), Vec3(0.2, 0.2, 1), Vec3(-0.3, 0.2, 1)};
  Vec3 c[kHomographySampleSize] = {Vec3(0, 0, 1), Vec3(0.1, 0.1, 1), Vec3(0.2, 0.2, 1), Vec3(-0.3, 0.2, 1)};
  Mat3 H;
  EXPECT_FALSE(solve_homography_4pt(r, c, H));
}

TEST(Homography, LeastSquaresDltAndRefinementFitNoisyPlanes) {
  test::SceneRng rng(12);
  const PlaneCase c = random_plane_case(rng);
  std::vector<Vec3> cur;
  std::vector<Vec3> ref = points_on_plane(c, rng, 200, cur);
  const double sigma = 0.5 / 500.0;
  for (auto& p : cur) p.head<2>() += sigma * rng.gaussian2();
  const std::vector<std::uint8_t> all(ref.size(), 1);
  Mat3 H;
  ASSERT_TRUE(fit_homography_dlt(ref, cur, all, H));
  // Transfer error of the fit on noise-free copies of the points: well under the noise.
  auto mean_transfer = [&](const Mat3& M) {
    double sum = 0;
    for (std::size_t i = 0; i < ref.size(); ++i)
      sum += ((M * ref[i]).hnormalized() - (c.H() * ref[i]).hnormalized()).norm();
    return sum / ref.size();
  };
  EXPECT_LT(mean_transfer(H), 0.5 * sigma);
  const LmSummary summary = refine_homography(ref, cur, all, H);
  EXPECT_LE(summary.final_cost, summary.initial_cost);
  EXPECT_LT(mean_transfer(H), 0.5 * sigma);
}

TEST(Homography, SampsonErrorIsTheGeometricDistance) {
  // For H = I, moving x_cur by delta puts the pair at distance |delta|/sqrt(2)
  // from the graph {x_cur = x_ref} in 4-D: the midpoint is the closest point.
  const Mat3 I = Mat3::Identity();
  const Vec3 x(0.1, -0.2, 1.0);
  const Vec3 delta(0.003, -0.004, 0.0);
  EXPECT_NEAR(homography_sampson_sq(I, x, x), 0.0, 1e-20);
  EXPECT_NEAR(homography_sampson_sq(I, x, x + delta), delta.squaredNorm() / 2.0, 1e-12);
  // Scale and sign of H do not matter.
  EXPECT_NEAR(homography_sampson_sq(-3.0 * I, x, x + delta), delta.squaredNorm() / 2.0, 1e-12);
}

TEST(HomographyDecomposition, RecoversMotionAndPlaneExactly) {
  test::SceneRng rng(13);
  for (int trial = 0; trial < 200; ++trial) {
    const PlaneCase c = random_plane_case(rng);
    std::vector<Vec3> cur;
    const std::vector<Vec3> ref = points_on_plane(c, rng, 20, cur);
    const std::vector<std::uint8_t> all(ref.size(), 1);
    // Arbitrary sign and scale, as a DLT would return it.
    const double scale = (trial % 2 == 0 ? -1.0 : 1.0) * rng.uniform(0.1, 10.0);
    const Mat3 Hn = normalise_homography(scale * c.H(), ref, all);
    EXPECT_LT((Hn - c.H()).norm(), 1e-9) << "trial " << trial;
    const PlanarMotions motions = decompose_homography(Hn);
    ASSERT_FALSE(motions.pure_rotation);
    ASSERT_EQ(motions.count, 4) << "trial " << trial;
    bool found = false;
    for (int k = 0; k < motions.count; ++k) {
      const PlanarMotion& m = motions.motions[k];
      EXPECT_NEAR(m.R_cur_ref.determinant(), 1.0, 1e-9);
      EXPECT_LT((m.R_cur_ref.transpose() * m.R_cur_ref - Mat3::Identity()).norm(), 1e-9);
      EXPECT_NEAR(m.n_ref.norm(), 1.0, 1e-12);
      EXPECT_LT((m.R_cur_ref + m.t_over_d * m.n_ref.transpose() - Hn).norm(), 1e-9);
      found = found || ((m.R_cur_ref - c.R).norm() < 1e-8 && (m.t_over_d - c.t / c.d).norm() < 1e-8 &&
                        (m.n_ref - c.n).norm() < 1e-8);
    }
    EXPECT_TRUE(found) << "trial " << trial;
  }
}

TEST(HomographyDecomposition, PureRotationIsFlagged) {
  const Mat3 R = so3_exp(Vec3(0.05, -0.1, 0.02));
  const PlanarMotions motions = decompose_homography(R);
  ASSERT_TRUE(motions.pure_rotation);
  EXPECT_LT((motions.motions[0].R_cur_ref - R).norm(), 1e-9);
}

struct PlanarScene {
  std::vector<Vec3> ref, cur;
  std::vector<std::uint8_t> all;
};

PlanarScene homogeneous_scene(const test::SceneSpec& spec) {
  const test::Scene scene = test::make_scene(spec);
  PlanarScene out;
  for (std::size_t i = 0; i < scene.xy_ref.size(); ++i) {
    out.ref.push_back(homogeneous(scene.xy_ref[i]));
    out.cur.push_back(homogeneous(scene.xy_cur[i]));
  }
  out.all.assign(out.ref.size(), 1);
  return out;
}

test::SceneSpec slanted_wall() {
  // Seen while moving sideways and forward: the second decomposition that
  // survives the sign test puts part of the wall behind the camera. With
  // the step mostly sideways (1.5 m against 0.4 m forward) that part is the
  // left sixth of the view (n' = (0.91, 0.05, 0.42)), so every random draw
  // of 150 points has a score of points in it; a 0.9 m step tilts n' until
  // it only grazes the image corner and the test rests on a lucky draw.
  test::SceneSpec spec;
  spec.planar = true;
  spec.plane_normal_ref = Vec3(0.3, -0.2, 1.0).normalized();
  spec.plane_distance_m = 6.0;
  spec.R_cur_ref = so3_exp(Vec3(0.02, 0.08, -0.01));
  spec.t_cur_ref = Vec3(1.5, 0.1, 0.4);
  spec.points = 150;
  return spec;
}

test::SceneSpec ground_ahead() {
  // Driving forward over flat ground: both decompositions keep every point
  // visible, so a pure plane cannot tell them apart.
  test::SceneSpec spec;
  spec.planar = true;
  spec.plane_normal_ref = Vec3(0.0, 1.0, 0.4).normalized();
  spec.plane_distance_m = 1.5;
  spec.R_cur_ref = so3_exp(Vec3(0.01, 0.02, 0.0));
  spec.t_cur_ref = Vec3(0.05, 0.0, 0.6);
  spec.points = 150;
  return spec;
}

// The pose chosen from H for noise-free correspondences: a tight epipolar threshold.
PlanarPose exact_planar_pose(const Mat3& H, const PlanarScene& s, const std::vector<std::uint8_t>& inliers) {
  PlanarPoseParams params;
  params.essential_threshold_sq = 1e-6;
  return choose_planar_pose(H, s.ref, s.cur, inliers, params);
}

// The homography fitted to every point of the spec's scene, and the pose chosen from it.
void fit_and_choose(const test::SceneSpec& spec, PlanarPose* pose) {
  const PlanarScene s = homogeneous_scene(spec);
  Mat3 H;
  ASSERT_TRUE(fit_homography_dlt(s.ref, s.cur, s.all, H));
  *pose = exact_planar_pose(H, s, s.all);
  ASSERT_TRUE(pose->ok);
}

TEST(PlanarPose, VisibilityPicksTheTrueMotion) {
  const test::SceneSpec spec = slanted_wall();
  PlanarPose pose;
  ASSERT_NO_FATAL_FAILURE(fit_and_choose(spec, &pose));
  EXPECT_FALSE(pose.ambiguous);
  EXPECT_LT(test::rotation_error_deg(pose.pose.R_cur_ref, spec.R_cur_ref), 1e-6);
  EXPECT_LT(test::direction_error_deg(pose.pose.t_cur_ref, spec.t_cur_ref), 1e-6);
  EXPECT_LT((pose.n_ref - spec.plane_normal_ref).norm(), 1e-8);
  EXPECT_NEAR(pose.translation_over_depth, spec.t_cur_ref.norm() / spec.plane_distance_m, 1e-9);
}

TEST(PlanarPose, APurePlaneAheadIsAmbiguous) {
  const test::SceneSpec spec = ground_ahead();
  PlanarPose pose;
  ASSERT_NO_FATAL_FAILURE(fit_and_choose(spec, &pose));
  EXPECT_TRUE(pose.ambiguous);
  EXPECT_GT(pose.alternative_rotation_deg, 1.0);
}

TEST(PlanarPose, OffPlanePointsBreakTheAmbiguity) {
  // The same drive with a fifth of the points off the ground (kerbs, cars):
  // only the true motion also satisfies their epipolar constraints. The
  // homography here is the plane's own, its inliers the ground points.
  test::SceneSpec spec = ground_ahead();
  spec.off_plane_fraction = 0.2;
  spec.points = 200;
  const PlanarScene s = homogeneous_scene(spec);
  const Mat3 H = spec.R_cur_ref + spec.t_cur_ref * spec.plane_normal_ref.transpose() / spec.plane_distance_m;
  std::vector<std::uint8_t> on_plane(s.ref.size());
  for (std::size_t i = 0; i < s.ref.size(); ++i) on_plane[i] = homography_sampson_sq(H, s.ref[i], s.cur[i]) < 1e-12;
  const PlanarPose pose = exact_planar_pose(H, s, on_plane);
  ASSERT_TRUE(pose.ok);
  EXPECT_FALSE(pose.ambiguous);
  EXPECT_LT(test::rotation_error_deg(pose.pose.R_cur_ref, spec.R_cur_ref), 1e-6);
  EXPECT_LT(test::direction_error_deg(pose.pose.t_cur_ref, spec.t_cur_ref), 1e-6);
}

}  // namespace
}  // namespace uno
