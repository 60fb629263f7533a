// --camera-height: metres from ground heights, without position jumps.
#include "cli/camera_height_scale.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uno::cli {
namespace {

PoseEstimate at_z(double z_map, double ground_height = kNoGroundHeight,
                  TrackingState state = TrackingState::kTracking) {
  PoseEstimate e;
  e.state = state;
  e.T_world_cam = SE3(Mat3::Identity(), Vec3(0.0, 0.0, z_map));
  e.ground_height = ground_height;
  return e;
}

TEST(CameraHeightScale, NoMetricPoseBeforeTheFirstGroundFit) {
  CameraHeightScale scale(1.6);
  EXPECT_FALSE(scale.apply(at_z(0.5)).has_pose());
  const PoseEstimate first = scale.apply(at_z(1.0, 0.8));  // 1.6 m / 0.8 units
  ASSERT_TRUE(first.has_pose());
  EXPECT_DOUBLE_EQ(first.T_world_cam.translation().z(), 2.0);  // from the map's origin
  EXPECT_DOUBLE_EQ(first.ground_height, 1.6);
  EXPECT_DOUBLE_EQ(scale.apply(at_z(2.0)).T_world_cam.translation().z(), 4.0);
}

TEST(CameraHeightScale, ANewScaleDoesNotMoveThePosition) {
  CameraHeightScale scale(1.0);
  scale.apply(at_z(0.0, 1.0));  // scale 1
  EXPECT_DOUBLE_EQ(scale.apply(at_z(3.0)).T_world_cam.translation().z(), 3.0);
  // A second fit (0.25 units: scale 4); the median of two is their mean.
  const PoseEstimate refit = scale.apply(at_z(4.0, 0.25));
  EXPECT_DOUBLE_EQ(refit.T_world_cam.translation().z(), 4.0) << "re-anchored where the old scale left it";
  EXPECT_DOUBLE_EQ(scale.metres_per_unit(), 2.5);
  EXPECT_DOUBLE_EQ(scale.apply(at_z(5.0)).T_world_cam.translation().z(), 6.5);
}

TEST(CameraHeightScale, MedianIgnoresOneBadFitAndRecoveryStartsAfresh) {
  CameraHeightScale scale(1.0);
  for (double h : {0.5, 0.5, 0.5, 50.0}) scale.apply(at_z(0.0, h));
  EXPECT_DOUBLE_EQ(scale.metres_per_unit(), 2.0);
  scale.apply(at_z(0.0, kNoGroundHeight, TrackingState::kRecovered));
  EXPECT_DOUBLE_EQ(scale.metres_per_unit(), 2.0) << "the last scale holds until the new map's first fit";
  scale.apply(at_z(0.0, 0.1));
  EXPECT_DOUBLE_EQ(scale.metres_per_unit(), 10.0) << "the old map's fits are forgotten";
  EXPECT_EQ(scale.measurements(), 5u);
}

TEST(CameraHeightScale, FramesWithoutPosePassThrough) {
  CameraHeightScale scale(1.0);
  scale.apply(at_z(0.0, 1.0));
  EXPECT_FALSE(scale.apply(at_z(1.0, 1.0, TrackingState::kNoEstimate)).has_pose());
  EXPECT_EQ(scale.measurements(), 1u);
}

}  // namespace
}  // namespace uno::cli
