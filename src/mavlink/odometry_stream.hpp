// OdometryStream: uno's estimates, one per frame in order, as the ODOMETRY
// messages a PX4 flight controller fuses as external vision.
//
// Frames (PX4's convention for vision: docs.px4.io, "Using Vision or
// Motion Capture Systems"): frame_id MAV_FRAME_LOCAL_FRD (the world, Z
// down, heading arbitrary: uno does not know north) and child_frame_id
// MAV_FRAME_BODY_FRD (velocities in the body frame). uno's world is its
// first camera's optical frame (x right, y down, z forward) and the body is
// the camera itself, so the camera is assumed mounted looking forward along
// the vehicle's x axis; both are re-expressed as FRD (forward = optical z,
// right = optical x, down = optical y).
//
// Estimates must be metric already (the CLI's scale stage). Velocities are
// differences of consecutive poses, NaN for the first pose after a gap or
// a re-initialisation; covariances are unknown to uno's back-end, so their
// first elements are NaN (PX4 then uses its EKF2_EVP/EVV/EVA_NOISE
// parameters). reset_counter counts re-initialisations (kRecovered: the
// pose may jump). quality: 100 tracking, 50 on the first poses of a map
// (initialising, recovered), -1 without a pose (the message's "odometry
// has failed"; position and attitude NaN).
#pragma once

#include <cstdint>

#include "mavlink/mavlink_messages.hpp"
#include "uno/pose_estimate.hpp"

namespace uno::mavlink {

inline constexpr std::int8_t kQualityTracking = 100;
inline constexpr std::int8_t kQualityNewMap = 50;
inline constexpr std::int8_t kQualityFailed = -1;

// T_localfrd_body from T_world_cam (both axes conventions above).
SE3 frd_pose(const SE3& T_world_cam);

class OdometryStream {
 public:
  OdometryMessage next(const PoseEstimate& estimate);
  std::uint8_t reset_counter() const { return reset_counter_; }

 private:
  bool has_previous_ = false;  // the frame before had a pose of the same map
  SE3 previous_T_frd_body_;
  TimeNs previous_t_ns_ = 0;
  std::uint8_t reset_counter_ = 0;
};

}  // namespace uno::mavlink
