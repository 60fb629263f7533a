// uno's Foxglove channels, one table for the live view
// (platform/foxglove_ws) and the MCAP file (mcap_pose_sink.hpp): the same
// topics, schemas and JSON texts, so a recorded run and a watched one show
// alike in the Foxglove app.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

namespace uno::io {

// The channels; their values are the live view's channel ids and the MCAP
// file's (schema and channel ids alike: one schema per channel).
enum class FoxgloveChannel : std::uint32_t {
  kPose = 1,   // /uno/pose, foxglove.PoseInFrame: every frame with a pose
  kPath = 2,   // /uno/path, foxglove.PosesInFrame: the path so far, at most once per kPathPeriod
  kState = 3,  // /uno/state, uno.TrackingState: every frame
  // From frame copies (live_frame.hpp), at most every kLiveImagePeriod:
  kImage = 4,        // /uno/image, foxglove.RawImage: the frame, downsampled, mono8
  kFeatures = 5,     // /uno/features, foxglove.ImageAnnotations: the tracked features over it
  kCalibration = 6,  // /uno/camera_info, foxglove.CameraCalibration: of the sent image
  kStages = 7,       // /uno/stages, uno.StageTimes: CPU ms per frame of each VO stage
};
inline constexpr std::size_t kFoxgloveChannelCount = 7;

struct FoxgloveChannelSpec {
  FoxgloveChannel id;
  std::string_view topic, schema_name, schema;  // schema: a JSON Schema; messages are JSON
};

// Every channel, in id order.
std::span<const FoxgloveChannelSpec> foxglove_channels();

}  // namespace uno::io
