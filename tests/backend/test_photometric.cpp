// The photometric term: its Jacobians against central differences, a
// window where it alone recovers perturbed poses, no heap per solve, and
// the same bits from a repeated solve.
#include <cstring>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "backend/bundle_adjuster.hpp"
#include "backend/photometric_residual.hpp"
#include "backend/se3_tangent.hpp"
#include "core/prng.hpp"
#include "photometric_scene.hpp"
#include "support/allocation_counter.hpp"

namespace uno {
namespace {

constexpr double kStep = 1e-6;
using PatternVector = Eigen::Matrix<double, kPatternPixels, 1>;

// A u8 image whose intensity is linear in the pixel (40 + x + y), with a
// readable border: bilinear samples and central differences are then exact,
// so the residual is a smooth function of the unknowns to compare against.
struct RampImage {
  static constexpr int kWidth = 100, kHeight = 80, kBorder = kImageBorderPx;
  std::vector<std::uint8_t> pixels;
  ImageView view;
  RampImage() : pixels(static_cast<std::size_t>((kWidth + 2 * kBorder) * (kHeight + 2 * kBorder))) {
    const int stride = kWidth + 2 * kBorder;
    for (int y = -kBorder; y < kHeight + kBorder; ++y)
      for (int x = -kBorder; x < kWidth + kBorder; ++x)
        pixels[static_cast<std::size_t>((y + kBorder) * stride + x + kBorder)] = static_cast<std::uint8_t>(60 + x + y);
    view = {pixels.data() + kBorder * stride + kBorder, kWidth, kHeight, stride};
  }
};

Camera distorted_camera() {
  const CameraIntrinsics k{.type = CameraModelType::kRadTan,
                           .fx = 90.0,
                           .fy = 85.0,
                           .cx = 49.5,
                           .cy = 39.5,
                           .dist = {-0.05, 0.01, 0.001, -0.002, 0.0},
                           .width = RampImage::kWidth,
                           .height = RampImage::kHeight};
  return *Camera::create(k);
}

TEST(PhotometricResidual, JacobiansMatchNumeric) {
  const RampImage ramp;
  const Camera camera = distorted_camera();
  const SE3 T_host_world = SE3::exp((Vec6() << 0.1, -0.2, 0.3, 0.02, -0.01, 0.03).finished());
  const SE3 T_target_world = SE3::exp((Vec6() << 0.05, 0.02, -0.04, 0.01, 0.02, -0.01).finished()) * T_host_world;
  const Vec2 xy_host(0.08, -0.05);
  const double inv_depth = 0.3;
  const PatternValues host_values = {0.3, 0.32, 0.35, 0.31, 0.33, 0.36, 0.34, 0.37};
  const Brightness host{0.05, 0.01}, target{-0.03, 0.02};
  Vec2 uv0;
  ASSERT_TRUE(camera.distort(xy_host, &uv0));
  for (const double scale : {1.0, 0.5}) {
    PatternBearings xy;
    ASSERT_TRUE(pattern_bearings(camera, uv0, scale, &xy));
    auto residual = [&](const SE3& T_tw, const SE3& T_hw, double d, const Brightness& bh, const Brightness& bt) {
      PatternValues r{};
      EXPECT_TRUE(
          photometric_residual(T_tw * T_hw.inverse(), xy, d, host_values, bh, bt, camera, scale, ramp.view, &r));
      Eigen::Matrix<double, kPatternPixels, 1> out = Eigen::Matrix<double, kPatternPixels, 1>::Zero();
      for (int i = 0; i < kPatternPixels; ++i) out[i] = r[static_cast<std::size_t>(i)];
      return out;
    };
    PhotometricLinearization lin;
    ASSERT_TRUE(linearize_photometric(T_target_world * T_host_world.inverse(), xy, inv_depth, host_values, host, target,
                                      camera, scale, ramp.view, &lin));
    const PatternVector r0 = residual(T_target_world, T_host_world, inv_depth, host, target);
    for (int i = 0; i < kPatternPixels; ++i) EXPECT_NEAR(lin.residual[static_cast<std::size_t>(i)], r0[i], 1e-12);
    for (int j = 0; j < 6; ++j) {
      const Vec6 e = kStep * Vec6::Unit(j);
      const PatternVector dt = (residual(SE3::exp(e) * T_target_world, T_host_world, inv_depth, host, target) -
                                residual(SE3::exp(-e) * T_target_world, T_host_world, inv_depth, host, target)) /
                               (2 * kStep);
      const PatternVector dh = (residual(T_target_world, SE3::exp(e) * T_host_world, inv_depth, host, target) -
                                residual(T_target_world, SE3::exp(-e) * T_host_world, inv_depth, host, target)) /
                               (2 * kStep);
      for (int i = 0; i < kPatternPixels; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        const Vec2& g = lin.gradient[k];
        EXPECT_NEAR(g.dot(lin.J_uv_target[k].col(j)), dt[i], 1e-6) << "target " << j;
        EXPECT_NEAR(g.dot(lin.J_uv_host[k].col(j)), dh[i], 1e-6) << "host " << j;
      }
    }
    const PatternVector dd = (residual(T_target_world, T_host_world, inv_depth + kStep, host, target) -
                              residual(T_target_world, T_host_world, inv_depth - kStep, host, target)) /
                             (2 * kStep);
    for (int i = 0; i < kPatternPixels; ++i)
      EXPECT_NEAR(lin.gradient[static_cast<std::size_t>(i)].dot(lin.J_uv_inv_depth[static_cast<std::size_t>(i)]), dd[i],
                  1e-6);
    for (int j = 0; j < 4; ++j) {
      Brightness hp = host, hm = host, tp = target, tm = target;
      double* fields_p[4] = {&hp.a, &hp.b, &tp.a, &tp.b};
      double* fields_m[4] = {&hm.a, &hm.b, &tm.a, &tm.b};
      *fields_p[j] += kStep;
      *fields_m[j] -= kStep;
      const PatternVector db = (residual(T_target_world, T_host_world, inv_depth, hp, tp) -
                                residual(T_target_world, T_host_world, inv_depth, hm, tm)) /
                               (2 * kStep);
      for (int i = 0; i < kPatternPixels; ++i)
        EXPECT_NEAR(lin.J_brightness[static_cast<std::size_t>(i)][j], db[i], 1e-7) << "brightness " << j;
    }
  }
}

BundleAdjusterOptions photometric_options() {
  BundleAdjusterOptions options;
  options.photometric_weight = 1.0;
  options.max_iterations = 15;
  return options;
}

// Keyframes 2 and 3 start 2-3 cm and ~0.6 deg off, the points' depths 5 %
// off; no reprojection residual at all. What is left at convergence (1-2 mm
// at 4 m) is the u8 images' quantisation on a plane, where small rotations
// and translations look alike.
void perturb(BundleProblem* problem) {
  problem->keyframe(2).T_cam_world = SE3::exp((Vec6() << 0.02, -0.01, 0.015, 0.006, -0.004, 0.005).finished()) *
                                     problem->keyframe(2).T_cam_world;
  problem->keyframe(3).T_cam_world = SE3::exp((Vec6() << -0.015, 0.02, -0.01, -0.005, 0.006, 0.004).finished()) *
                                     problem->keyframe(3).T_cam_world;
  for (int p = 0; p < problem->num_photometric_points(); ++p) problem->photometric_point(p).inv_depth_per_m *= 1.05;
}

double pose_error(const SE3& a, const SE3& b) { return se3_log(a * b.inverse()).norm(); }

TEST(PhotometricBundle, PhotometricAloneRecoversPerturbedPoses) {
  const test::PhotometricScene scene = test::make_photometric_scene(
      {.width = 320, .height = 240, .focal_px = 320.0, .points_per_keyframe = 48});
  auto problem = std::make_unique<BundleProblem>();
  test::fill_photometric_problem(scene, 3, problem.get());
  ASSERT_GT(problem->num_photometric_points(), 60);
  perturb(problem.get());
  const double before = pose_error(problem->keyframe(2).T_cam_world, scene.T_cam_world[2]);
  auto adjuster = std::make_unique<BundleAdjuster>(photometric_options());
  const BundleReport report = adjuster->solve(*problem);
  ASSERT_TRUE(report.ok) << report.reason;
  EXPECT_LT(report.final_cost, report.initial_cost);
  EXPECT_GT(report.photometric_points, 60);
  EXPECT_GT(report.final_terms.photometric, 0.0);
  EXPECT_EQ(report.final_terms.reprojection, 0.0);
  for (int k = 2; k < 4; ++k) {
    const double after = pose_error(problem->keyframe(k).T_cam_world, scene.T_cam_world[static_cast<std::size_t>(k)]);
    EXPECT_LT(after, 0.1 * before) << "keyframe " << k << " before " << before << " after " << after;
  }
}

TEST(PhotometricBundle, SolveDoesNotAllocateAndRepeatsBitForBit) {
  const test::PhotometricScene scene = test::make_photometric_scene();
  auto start = std::make_unique<BundleProblem>();
  test::fill_photometric_problem(scene, 3, start.get());
  perturb(start.get());
  auto problem = std::make_unique<BundleProblem>(*start);
  auto adjuster = std::make_unique<BundleAdjuster>(photometric_options());
  const std::size_t before = test::allocation_count();
  const BundleReport first = adjuster->solve(*problem);
  const std::size_t after = test::allocation_count();
  ASSERT_TRUE(first.ok);
  EXPECT_EQ(after - before, 0u);
  const SE3 first_pose = problem->keyframe(3).T_cam_world;
  *problem = *start;
  auto other = std::make_unique<BundleAdjuster>(photometric_options());
  const BundleReport second = other->solve(*problem);
  EXPECT_EQ(std::memcmp(&first.final_cost, &second.final_cost, sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(first_pose.translation().data(), problem->keyframe(3).T_cam_world.translation().data(),
                        3 * sizeof(double)),
            0);
}

// The balance by residuals: the photometric term's weight follows the
// corners' measured noise (squared), and is left alone when it is off.
TEST(PhotometricBundle, BalanceFollowsTheCornersNoise) {
  const test::PhotometricScene scene = test::make_photometric_scene();
  auto factor = [&](double corner_noise_px, bool balance) {
    auto problem = std::make_unique<BundleProblem>();
    test::fill_photometric_problem(scene, 3, problem.get());
    Prng prng(5);
    for (const PhotometricPoint& point : scene.points) {  // each point also a tracked corner
      const int l = *problem->add_landmark(
          {.host_keyframe = point.host_keyframe, .xy_host = point.xy_host, .inv_depth_per_m = point.inv_depth_per_m});
      for (int k = 0; k < problem->num_keyframes(); ++k) {
        if (k == point.host_keyframe) continue;
        const SE3 T = scene.T_cam_world[static_cast<std::size_t>(k)] *
                      scene.T_cam_world[static_cast<std::size_t>(point.host_keyframe)].inverse();
        const Vec3 q = inverse_depth_point_in_target(T, point.xy_host, point.inv_depth_per_m);
        const Vec2 noise(prng.uniform_in(-1.0, 1.0), prng.uniform_in(-1.0, 1.0));
        (void)problem->add_observation(l, k, project_normalized(q) + corner_noise_px / 160.0 * noise);
      }
    }
    BundleAdjusterOptions options = photometric_options();
    options.photometric_balance_by_residuals = balance;
    options.photometric_reference_pixel_sigma_norm = 1.0 / 160.0;
    auto adjuster = std::make_unique<BundleAdjuster>(options);
    const BundleReport report = adjuster->solve(*problem);
    EXPECT_TRUE(report.ok) << report.reason;
    return report.photometric_balance;
  };
  const double noisy = factor(1.0, true), clean = factor(0.1, true);
  EXPECT_GT(noisy, 0.0);
  EXPECT_NEAR(clean / noisy, 0.01, 0.003);  // (0.1 / 1)^2, up to the medians' sampling
  EXPECT_EQ(factor(1.0, false), 1.0);
}

}  // namespace
}  // namespace uno
