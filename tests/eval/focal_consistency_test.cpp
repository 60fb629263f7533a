// FocalConsistency on the synthetic drone, whose images are rendered with
// exactly known intrinsics and poses: the scan must find the rendering
// focal length, and the error of a calibration that is 2 % off.
#include "eval/focal_consistency.hpp"

#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "uno/tools/synthetic.hpp"

namespace uno::test {
namespace {

constexpr int kFrames = 40;                // 2 s of the drone's rotations at 20 Hz
constexpr double kScaleTolerance = 0.003;  // the scan's grid step is 0.005

// Feeds the first kFrames of the synthetic drone to a check built on `camera`.
FocalScan scan_drone(double calibration_scale) {
  SyntheticConfig config;
  config.profile = MotionProfile::kDrone;
  config.frames = kFrames;
  auto sequence = SyntheticSequence::create(config);
  EXPECT_TRUE(sequence.ok()) << sequence.error().message;
  if (!sequence.ok()) return {};
  CameraIntrinsics k = (*sequence)->camera().intrinsics();
  k.fx *= calibration_scale;
  k.fy *= calibration_scale;
  auto camera = Camera::create(k);
  EXPECT_TRUE(camera.ok());
  if (!camera.ok()) return {};
  FocalConsistency check(*camera);
  EXPECT_TRUE(check.configure().ok());
  const Trajectory& gt = (*sequence)->groundtruth();
  for (int i = 0; i < kFrames; ++i) {
    auto frame = (*sequence)->next();
    EXPECT_TRUE(frame.ok() && frame->has_value());
    if (!frame.ok() || !frame->has_value()) return {};
    EXPECT_TRUE(check.add_frame((**frame).image, gt[static_cast<std::size_t>(i)].T_world_cam).ok());
  }
  const FocalScan scan = check.scan();
  std::printf("[ focal scan ] calibration x%.2f: best scale %.4f over %d observations\n", calibration_scale,
              scan.best_scale, scan.observations);
  return scan;
}

TEST(FocalConsistency, FindsTheRenderingFocalLength) {
  const FocalScan scan = scan_drone(1.0);
  ASSERT_GT(scan.observations, 1000);
  EXPECT_TRUE(scan.observable);
  EXPECT_NEAR(scan.best_scale, 1.0, kScaleTolerance);
}

TEST(FocalConsistency, MeasuresACalibrationTwoPercentLong) {
  // A calibration 2 % long: the images want it shorter by that much.
  const FocalScan scan = scan_drone(1.02);
  EXPECT_TRUE(scan.observable);
  EXPECT_NEAR(scan.best_scale, 1.0 / 1.02, kScaleTolerance);
}

TEST(FocalConsistency, RejectsBadOptionsAndImages) {
  CameraIntrinsics k;
  k.fx = k.fy = 200.0;
  k.cx = 159.5;
  k.cy = 119.5;
  k.width = 320;
  k.height = 240;
  auto camera = Camera::create(k);
  ASSERT_TRUE(camera.ok());
  FocalConsistency check(*camera);
  FocalScanOptions bad;
  bad.views = 0;
  EXPECT_EQ(check.configure(bad).error().code, ErrorCode::kUsage);
  ASSERT_TRUE(check.configure().ok());
  const std::vector<std::uint8_t> pixels(32 * 32, 128);
  const ImageView wrong_size{pixels.data(), 32, 32, 32};
  EXPECT_EQ(check.add_frame(wrong_size, SE3()).error().code, ErrorCode::kInput);
  // Nothing tracked yet: an empty scan, not a made-up answer.
  const FocalScan empty = check.scan();
  EXPECT_EQ(empty.observations, 0);
  EXPECT_FALSE(empty.observable);
}

}  // namespace
}  // namespace uno::test
