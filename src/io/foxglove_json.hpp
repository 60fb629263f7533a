// Foxglove's well-known message types as JSON, for the MCAP file
// (mcap_pose_sink.hpp) and the live view (platform/foxglove_ws): the same
// schemas and the same texts, so a recorded run and a watched one show
// alike. Texts are formatted into caller buffers: no allocation.
#pragma once

#include <cstddef>
#include <span>
#include <string_view>

#include "uno/pose_estimate.hpp"

namespace uno::io {

// JSON Schemas: the subset of each Foxglove schema uno fills.
extern const std::string_view kPoseInFrameSchema;    // foxglove.PoseInFrame
extern const std::string_view kPosesInFrameSchema;   // foxglove.PosesInFrame
extern const std::string_view kTrackingStateSchema;  // uno.TrackingState

// The frame every pose is in: uno's first camera (optical axes).
inline constexpr std::string_view kWorldFrameId = "world";

struct TimedPose {
  TimeNs t_ns = 0;
  SE3 T_world_cam;
};

// Each returns the text's length, or 0 if it does not fit in capacity
// (the caller drops the message). t_ns < 0 is written as 0.
std::size_t format_pose_in_frame(const PoseEstimate& estimate, char* out, std::size_t capacity);
std::size_t format_tracking_state(const PoseEstimate& estimate, char* out, std::size_t capacity);
// The path so far: poses in order, stamped with the last one's time.
std::size_t format_poses_in_frame(std::span<const TimedPose> poses, char* out, std::size_t capacity);

}  // namespace uno::io
