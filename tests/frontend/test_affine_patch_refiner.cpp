// AffinePatchRefiner on analytically rendered images: a patch under a
// known affine warp (rotation, zoom, brightness offset) is found to within
// a few hundredths of a pixel, the warp is followed as it grows, and
// patches it cannot refine are left as they were.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/LU>

#include "frontend/affine_patch_refiner.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

using test::SmoothTexture;

constexpr int kWidth = 160;
constexpr int kHeight = 120;
// The KLT tests' bound (test_klt_tracker.cpp): bilinear resampling of the
// moved image at fractional positions alone costs a few hundredths.
constexpr double kCentreAccuracyPx = 0.05;
constexpr double kWarpAccuracy = 0.01;

// Image 1 of a scene whose point c0 of image 0 moved to c1 with the linear
// map A around it: pixel x shows texture(A^-1 (x - c1) + c0) + offset.
Image render_affine(const SmoothTexture& texture, const Eigen::Matrix2d& A, const Eigen::Vector2d& c0,
                    const Eigen::Vector2d& c1, double offset = 0.0) {
  const Eigen::Matrix2d A_inv = A.inverse();
  Image image(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const Eigen::Vector2d p = A_inv * (Eigen::Vector2d(x, y) - c1) + c0;
      const double v = texture(p.x(), p.y()) + offset;
      image.at(x, y) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  return image;
}

Eigen::Matrix2d rotation_zoom(double angle_deg, double zoom) {
  const double a = angle_deg * std::numbers::pi / 180.0;
  Eigen::Matrix2d R;
  R << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return zoom * R;
}

double distance_px(const Vec2f& uv, const Eigen::Vector2d& truth) { return (uv.cast<double>() - truth).norm(); }

TEST(AffinePatchRefiner, FindsAPatchUnderRotationAndZoom) {
  const SmoothTexture texture(3);
  const Eigen::Vector2d c0(80.0, 60.0);
  const Eigen::Vector2d c1(83.3, 58.7);
  const Eigen::Matrix2d A = rotation_zoom(6.0, 1.06);
  const Image first = texture.render(kWidth, kHeight);
  const Image moved = render_affine(texture, A, c0, c1);
  const AffinePatchRefiner refiner;
  PatchTemplate t;
  refiner.make_template(first.view(), c0.cast<float>(), &t);
  ASSERT_TRUE(t.valid);
  Vec2f uv = (c1 + Eigen::Vector2d(0.6, -0.4)).cast<float>();  // where a translation-only KLT might stop
  ASSERT_TRUE(refiner.refine(moved.view(), &t, &uv));
  EXPECT_LT(distance_px(uv, c1), kCentreAccuracyPx);
  EXPECT_LT((t.M - A).cwiseAbs().maxCoeff(), kWarpAccuracy) << t.M;
}

TEST(AffinePatchRefiner, BrightnessOffsetDoesNotMoveThePatch) {
  const SmoothTexture texture(4);
  const Eigen::Vector2d c0(70.0, 50.0);
  const Eigen::Vector2d c1(71.25, 52.5);
  const Image first = texture.render(kWidth, kHeight);
  const Image brighter = render_affine(texture, Eigen::Matrix2d::Identity(), c0, c1, /*offset=*/15.0);
  const AffinePatchRefiner refiner;
  PatchTemplate t;
  refiner.make_template(first.view(), c0.cast<float>(), &t);
  ASSERT_TRUE(t.valid);
  Vec2f uv = c1.cast<float>() + Vec2f(0.3f, 0.3f);
  ASSERT_TRUE(refiner.refine(brighter.view(), &t, &uv));
  EXPECT_LT(distance_px(uv, c1), kCentreAccuracyPx);
  EXPECT_NEAR(t.offset, 15.0, 0.5);
}

// The warp carried from frame to frame follows a deformation that grows to
// 30 degrees and 25 % zoom, and every frame is matched against the first
// patch: the error does not accumulate.
TEST(AffinePatchRefiner, FollowsAGrowingDeformationWithoutDrift) {
  const SmoothTexture texture(5);
  const Eigen::Vector2d c0(80.0, 60.0);
  const Image first = texture.render(kWidth, kHeight);
  const AffinePatchRefiner refiner;
  PatchTemplate t;
  refiner.make_template(first.view(), c0.cast<float>(), &t);
  ASSERT_TRUE(t.valid);
  constexpr int kSteps = 10;
  Eigen::Vector2d previous = c0;
  for (int step = 1; step <= kSteps; ++step) {
    const Eigen::Matrix2d A = rotation_zoom(3.0 * step, 1.0 + 0.025 * step);
    const Eigen::Vector2d c1 = c0 + Eigen::Vector2d(0.7 * step, -0.45 * step);
    const Image frame = render_affine(texture, A, c0, c1);
    Vec2f uv = (c1 + 0.5 * (previous - c1)).cast<float>();  // halfway from the last position, as a lagging KLT
    ASSERT_TRUE(refiner.refine(frame.view(), &t, &uv)) << "step " << step;
    EXPECT_LT(distance_px(uv, c1), kCentreAccuracyPx) << "step " << step;
    EXPECT_LT((t.M - A).cwiseAbs().maxCoeff(), kWarpAccuracy) << "step " << step;
    previous = c1;
  }
}

TEST(AffinePatchRefiner, FlatPatchGetsNoTemplate) {
  const Image flat = test::constant_image(kWidth, kHeight, 128);
  const AffinePatchRefiner refiner;
  PatchTemplate t;
  refiner.make_template(flat.view(), Vec2f(80.0f, 60.0f), &t);
  EXPECT_FALSE(t.valid);
  Vec2f uv(80.5f, 60.5f);
  EXPECT_FALSE(refiner.refine(flat.view(), &t, &uv));
  EXPECT_EQ(uv, Vec2f(80.5f, 60.5f));
}

TEST(AffinePatchRefiner, PatchAtTheBorderGetsNoTemplate) {
  const SmoothTexture texture(6);
  const Image image = texture.render(kWidth, kHeight);
  const AffinePatchRefiner refiner;
  PatchTemplate t;
  refiner.make_template(image.view(), Vec2f(static_cast<float>(kAffinePatchHalf), 60.0f), &t);
  EXPECT_FALSE(t.valid) << "the gradient needs one pixel beyond the patch";
  refiner.make_template(image.view(), Vec2f(static_cast<float>(kAffinePatchHalf + 1), 60.0f), &t);
  EXPECT_TRUE(t.valid);
}

// A KLT result farther than max_shift_px from where the patch really is
// stays as it was: the refiner corrects drift, it does not re-track.
TEST(AffinePatchRefiner, StartFarFromThePatchIsLeftAlone) {
  const SmoothTexture texture(7);
  const Eigen::Vector2d c0(80.0, 60.0);
  const Eigen::Vector2d c1(82.0, 61.0);
  const Image first = texture.render(kWidth, kHeight);
  const Image moved = render_affine(texture, Eigen::Matrix2d::Identity(), c0, c1);
  const AffinePatchRefiner refiner;
  PatchTemplate t;
  refiner.make_template(first.view(), c0.cast<float>(), &t);
  ASSERT_TRUE(t.valid);
  const Vec2f start = (c1 + Eigen::Vector2d(2.5, 0.0)).cast<float>();
  Vec2f uv = start;
  EXPECT_FALSE(refiner.refine(moved.view(), &t, &uv));
  EXPECT_EQ(uv, start);
  EXPECT_EQ(t.M, Eigen::Matrix2d::Identity());
}

}  // namespace
}  // namespace uno
