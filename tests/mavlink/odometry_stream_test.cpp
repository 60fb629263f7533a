// Estimates as ODOMETRY values: the axes (optical -> FRD), velocities from
// consecutive poses, the reset counter and the quality per tracking state.
#include "mavlink/odometry_stream.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace uno::mavlink {
namespace {

constexpr TimeNs kFrameNs = 100'000'000;  // 10 Hz

PoseEstimate estimate_at(std::uint64_t index, TrackingState state, const SE3& T_world_cam) {
  PoseEstimate e;
  e.index = index;
  e.t_ns = static_cast<TimeNs>(index) * kFrameNs;
  e.state = state;
  e.T_world_cam = T_world_cam;
  return e;
}

// A right turn seen from above: about the optical y axis (down).
SE3 turned_right(double angle_rad, const Vec3& t) {
  return SE3(Eigen::AngleAxisd(angle_rad, Vec3::UnitY()).toRotationMatrix(), t);
}

TEST(OdometryStream, ForwardIsXRightIsYDownIsZ) {
  const SE3 T_frd_body = frd_pose(SE3(Mat3::Identity(), Vec3(2.0, 3.0, 5.0)));  // right 2, down 3, forward 5
  EXPECT_NEAR(T_frd_body.translation().x(), 5.0, 1e-12);
  EXPECT_NEAR(T_frd_body.translation().y(), 2.0, 1e-12);
  EXPECT_NEAR(T_frd_body.translation().z(), 3.0, 1e-12);
  // Turning right is a positive yaw about FRD's z (down).
  const Vec3 phi = so3_log(frd_pose(turned_right(0.3, Vec3::Zero())).rotation());
  EXPECT_NEAR(phi.z(), 0.3, 1e-12);
  EXPECT_NEAR(phi.x(), 0.0, 1e-12);
  EXPECT_NEAR(phi.y(), 0.0, 1e-12);
}

TEST(OdometryStream, VelocityFromConsecutivePosesInTheBodyFrame) {
  OdometryStream stream;
  const OdometryMessage first = stream.next(estimate_at(0, TrackingState::kInitialising, SE3()));
  EXPECT_TRUE(std::isnan(first.velocity_m_s[0]));
  EXPECT_TRUE(std::isnan(first.angular_rate_rad_s[2]));
  EXPECT_EQ(first.quality, kQualityNewMap);
  EXPECT_EQ(first.q_wxyz[0], 1.0f);
  // Turned 0.1 rad right and 1 m ahead along the new heading, 0.1 s later.
  const SE3 T = turned_right(0.1, turned_right(0.1, Vec3::Zero()).rotation() * Vec3(0.0, 0.0, 1.0));
  const OdometryMessage second = stream.next(estimate_at(1, TrackingState::kTracking, T));
  EXPECT_NEAR(second.velocity_m_s[0], 10.0f, 1e-4);  // forward in the body frame
  EXPECT_NEAR(second.velocity_m_s[1], 0.0f, 1e-4);
  EXPECT_NEAR(second.velocity_m_s[2], 0.0f, 1e-4);
  EXPECT_NEAR(second.angular_rate_rad_s[2], 1.0f, 1e-5);  // yaw rate, rad/s
  EXPECT_EQ(second.quality, kQualityTracking);
  EXPECT_EQ(second.time_usec, 100'000u);
  EXPECT_TRUE(std::isnan(second.pose_covariance[0]));
  EXPECT_TRUE(std::isnan(second.velocity_covariance[0]));
  EXPECT_EQ(second.frame_id, kFrameLocalFrd);
  EXPECT_EQ(second.child_frame_id, kFrameBodyFrd);
}

TEST(OdometryStream, LostIsFailedAndRecoveryCountsAReset) {
  OdometryStream stream;
  stream.next(estimate_at(0, TrackingState::kTracking, SE3()));
  const OdometryMessage lost = stream.next(estimate_at(1, TrackingState::kNoEstimate, SE3()));
  EXPECT_EQ(lost.quality, kQualityFailed);
  EXPECT_TRUE(std::isnan(lost.position_m[0]));
  EXPECT_TRUE(std::isnan(lost.q_wxyz[0]));
  EXPECT_EQ(lost.reset_counter, 0);
  const OdometryMessage back = stream.next(estimate_at(2, TrackingState::kTracking, SE3()));
  EXPECT_TRUE(std::isnan(back.velocity_m_s[0])) << "no velocity across a gap";
  for (std::uint64_t i = 3; i < 6; ++i) {
    const OdometryMessage recovered = stream.next(estimate_at(i, TrackingState::kRecovered, SE3()));
    EXPECT_EQ(recovered.reset_counter, i - 2);
    EXPECT_TRUE(std::isnan(recovered.velocity_m_s[0])) << "a reset may jump: no velocity across it";
    EXPECT_EQ(recovered.quality, kQualityNewMap);
  }
  EXPECT_EQ(stream.next(estimate_at(6, TrackingState::kTracking, SE3())).reset_counter, 3);
}

}  // namespace
}  // namespace uno::mavlink
