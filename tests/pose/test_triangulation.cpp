#include "pose/triangulation.hpp"

#include <vector>

#include <gtest/gtest.h>

#include "pose/reprojection_jacobian.hpp"
#include "pose_scene.hpp"

namespace uno {
namespace {

constexpr int kRandomCases = 500;

double deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// A second camera displaced by a random 0.2-1 m baseline and rotated by up to ~10 degrees.
SE3 random_relative_motion(Prng& prng) {
  const Vec3 rotation_axis = test::random_unit_vector(prng);
  const Vec3 phi = rotation_axis * prng.uniform_in(0.0, 0.17);
  const Vec3 baseline_direction = test::random_unit_vector(prng);
  const Vec3 c_ref = baseline_direction * prng.uniform_in(0.2, 1.0);
  const SE3 T_ref_cur(so3_exp(phi), c_ref);
  return T_ref_cur.inverse();
}

Vec2 project(const SE3& T, const Vec3& p) { return project_normalized(T * p); }

TEST(TwoViewTriangulation, ExactWithoutNoise) {
  Prng prng(31);
  for (int k = 0; k < kRandomCases; ++k) {
    const SE3 T_cur_ref = random_relative_motion(prng);
    const Vec3 p_ref = test::random_point_in_view(prng, SE3(), 2.0, 20.0);
    if ((T_cur_ref * p_ref).z() < 0.5) continue;  // must be in front of the second camera too
    const Triangulated t = triangulate_two_view(T_cur_ref, project(SE3(), p_ref), project(T_cur_ref, p_ref));
    ASSERT_TRUE(t.valid) << "case " << k;
    EXPECT_LT((t.p_ref - p_ref).norm(), 1e-9 * p_ref.norm()) << "case " << k;
    EXPECT_NEAR(t.depth_ref, p_ref.z(), 1e-9 * p_ref.z());
    EXPECT_NEAR(t.depth_cur, (T_cur_ref * p_ref).z(), 1e-9 * p_ref.z());
  }
}

TEST(TwoViewTriangulation, ParallaxIsTheAngleBetweenTheRays) {
  Prng prng(32);
  for (int k = 0; k < kRandomCases; ++k) {
    const SE3 T_cur_ref = random_relative_motion(prng);
    const Vec3 p_ref = test::random_point_in_view(prng, SE3(), 2.0, 20.0);
    if ((T_cur_ref * p_ref).z() < 0.5) continue;
    const Vec3 c_cur_ref = T_cur_ref.inverse().translation();
    const double expected = deg(std::acos(p_ref.normalized().dot((p_ref - c_cur_ref).normalized())));
    const Triangulated t = triangulate_two_view(T_cur_ref, project(SE3(), p_ref), project(T_cur_ref, p_ref));
    EXPECT_NEAR(t.parallax_deg, expected, 1e-6) << "case " << k;
  }
  // Symmetric sideways baseline of 1 m, point 10 m ahead in the middle: 2 atan(0.5 / 10).
  const SE3 T_cur_ref(Mat3::Identity(), Vec3(-1.0, 0.0, 0.0));
  const Vec3 p_ref(0.5, 0.0, 10.0);
  const Triangulated t = triangulate_two_view(T_cur_ref, project(SE3(), p_ref), project(T_cur_ref, p_ref));
  ASSERT_TRUE(t.valid);
  EXPECT_NEAR(t.parallax_deg, deg(2.0 * std::atan(0.05)), 1e-12);
}

TEST(TwoViewTriangulation, PointBehindACameraIsInvalid) {
  const SE3 T_cur_ref(Mat3::Identity(), Vec3(-1.0, 0.0, 0.0));
  // Behind both cameras: the projections exist but the forward rays diverge.
  const Vec3 behind(0.5, 0.2, -6.0);
  EXPECT_FALSE(triangulate_two_view(T_cur_ref, project(SE3(), behind), project(T_cur_ref, behind)).valid);
  // In front of the reference, behind the current camera (which moved 8 m forward past it).
  const SE3 T_forward(Mat3::Identity(), Vec3(0.3, 0.0, -8.0));
  const Vec3 p_ref(0.5, 0.2, 5.0);
  ASSERT_LT((T_forward * p_ref).z(), 0.0);
  EXPECT_FALSE(triangulate_two_view(T_forward, project(SE3(), p_ref), project(T_forward, p_ref)).valid);
}

TEST(TwoViewTriangulation, ParallelRaysAreInvalid) {
  // Pure rotation: both rays pass through the same centre.
  const SE3 T_cur_ref(so3_exp(Vec3(0.0, 0.1, 0.0)), Vec3::Zero());
  const Vec3 p_ref(0.3, -0.2, 5.0);
  const Triangulated t = triangulate_two_view(T_cur_ref, project(SE3(), p_ref), project(T_cur_ref, p_ref));
  EXPECT_FALSE(t.valid);
  EXPECT_NEAR(t.parallax_deg, 0.0, 1e-6);
  // Observations that are the same ray under a pure translation along it.
  const SE3 T_axial(Mat3::Identity(), Vec3(0, 0, -1));
  EXPECT_FALSE(triangulate_two_view(T_axial, Vec2(0.0, 0.0), Vec2(0.0, 0.0)).valid);
}

TEST(TwoViewTriangulation, NoisyObservationsGiveAPlausibleDepth) {
  Prng prng(33);
  const double sigma_norm = 0.5 / test::kSceneFocal_px;
  const SE3 T_cur_ref(Mat3::Identity(), Vec3(-0.5, 0.0, 0.0));  // 0.5 m sideways
  double sum_sq_rel_err = 0.0;
  constexpr int kTrials = 400;
  for (int k = 0; k < kTrials; ++k) {
    const Vec3 p_ref = test::random_point_in_view(prng, SE3(), 4.0, 6.0);
    const Vec2 n_ref = sigma_norm * test::gaussian_vec2(prng);
    const Vec2 n_cur = sigma_norm * test::gaussian_vec2(prng);
    const Triangulated t =
        triangulate_two_view(T_cur_ref, project(SE3(), p_ref) + n_ref, project(T_cur_ref, p_ref) + n_cur);
    ASSERT_TRUE(t.valid);
    sum_sq_rel_err += std::pow((t.depth_ref - p_ref.z()) / p_ref.z(), 2);
  }
  // First-order depth error: sigma_d / d ~ d * sqrt(2) sigma / b ~ 1.4 % at 5 m.
  const double rms_rel_err = std::sqrt(sum_sq_rel_err / kTrials);
  EXPECT_LT(rms_rel_err, 0.025);
  EXPECT_GT(rms_rel_err, 0.005);
}

struct MultiViewCase {
  std::vector<SE3> T_cam_world;
  std::vector<Vec2> xy;
  Vec3 p_world;
};

MultiViewCase random_multi_view(Prng& prng, int n_views, double sigma_norm) {
  MultiViewCase c;
  c.p_world = test::uniform_vec3(prng, -2.0, 2.0);
  for (int v = 0; v < n_views; ++v) {
    // Cameras on a ~1.5 m arc around a point 5 m in front of them, all looking at it.
    const Vec2 offset = test::uniform_vec2(prng, -1.5, 1.5);
    const Vec3 c_world = c.p_world + Vec3(offset.x(), offset.y(), -5.0);
    const Vec3 z = (c.p_world - c_world).normalized();
    const Vec3 x = Vec3::UnitY().cross(z).normalized();
    Mat3 R_world_cam;
    R_world_cam << x, z.cross(x), z;
    const SE3 T_cam_world = SE3(so3_exp(test::random_unit_vector(prng) * 0.05) * R_world_cam.transpose(), Vec3::Zero()) *
                            SE3(Mat3::Identity(), -c_world);
    c.T_cam_world.push_back(T_cam_world);
    c.xy.push_back(project(T_cam_world, c.p_world) + sigma_norm * test::gaussian_vec2(prng));
  }
  return c;
}

double reprojection_cost(const MultiViewCase& c, const Vec3& p) {
  double cost = 0.0;
  for (std::size_t i = 0; i < c.xy.size(); ++i) cost += (project(c.T_cam_world[i], p) - c.xy[i]).squaredNorm();
  return cost;
}

TEST(MultiViewTriangulation, ExactWithoutNoise) {
  Prng prng(41);
  for (int k = 0; k < 200; ++k) {
    const MultiViewCase c = random_multi_view(prng, 2 + k % 6, 0.0);
    Vec3 p;
    ASSERT_TRUE(triangulate_multi_view(c.T_cam_world, c.xy, &p)) << "case " << k;
    EXPECT_LT((p - c.p_world).norm(), 1e-9) << "case " << k;
  }
}

TEST(MultiViewTriangulation, NoisyResultMinimisesTheReprojectionError) {
  Prng prng(42);
  const double sigma_norm = 0.5 / test::kSceneFocal_px;
  for (int k = 0; k < 50; ++k) {
    const MultiViewCase c = random_multi_view(prng, 8, sigma_norm);
    Vec3 p;
    ASSERT_TRUE(triangulate_multi_view(c.T_cam_world, c.xy, &p));
    EXPECT_LT((p - c.p_world).norm(), 0.05);
    // Gauss-Newton converged: no small displacement lowers the cost.
    const double cost = reprojection_cost(c, p);
    for (int axis = 0; axis < 3; ++axis) {
      for (const double h : {-1e-5, 1e-5}) {
        EXPECT_GE(reprojection_cost(c, p + h * Vec3::Unit(axis)), cost) << "case " << k;
      }
    }
  }
}

TEST(MultiViewTriangulation, DegenerateInputIsRejected) {
  Prng prng(43);
  const MultiViewCase c = random_multi_view(prng, 4, 0.0);
  Vec3 p(1, 2, 3);
  EXPECT_FALSE(triangulate_multi_view(std::span<const SE3>(c.T_cam_world).first(1), std::span<const Vec2>(c.xy).first(1), &p));
  EXPECT_FALSE(triangulate_multi_view(c.T_cam_world, std::span<const Vec2>(c.xy).first(3), &p));
  // Three cameras sharing one centre (pure rotation): no depth.
  std::vector<SE3> same_centre;
  std::vector<Vec2> xy;
  const Vec3 p_world(0.2, 0.1, 5.0);
  for (int v = 0; v < 3; ++v) {
    same_centre.push_back(SE3(so3_exp(Vec3(0.0, 0.05 * v, 0.02 * v)), Vec3::Zero()));
    xy.push_back(project(same_centre.back(), p_world));
  }
  EXPECT_FALSE(triangulate_multi_view(same_centre, xy, &p));
  // A point behind the cameras.
  std::vector<SE3> two{SE3(), SE3(Mat3::Identity(), Vec3(-1, 0, 0))};
  const Vec3 behind(0.5, 0.2, -6.0);
  std::vector<Vec2> xy_behind{project(two[0], behind), project(two[1], behind)};
  EXPECT_FALSE(triangulate_multi_view(two, xy_behind, &p));
  EXPECT_EQ(p, Vec3(1, 2, 3));  // untouched on failure
}

}  // namespace
}  // namespace uno
