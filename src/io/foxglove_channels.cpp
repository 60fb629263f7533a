#include "io/foxglove_channels.hpp"

#include "io/foxglove_json.hpp"
#include "io/live_frame_json.hpp"

namespace uno::io {

std::span<const FoxgloveChannelSpec> foxglove_channels() {
  static const FoxgloveChannelSpec kChannels[] = {
      {FoxgloveChannel::kPose, "/uno/pose", "foxglove.PoseInFrame", kPoseInFrameSchema},
      {FoxgloveChannel::kPath, "/uno/path", "foxglove.PosesInFrame", kPosesInFrameSchema},
      {FoxgloveChannel::kState, "/uno/state", "uno.TrackingState", kTrackingStateSchema},
      {FoxgloveChannel::kImage, "/uno/image", "foxglove.RawImage", kRawImageSchema},
      {FoxgloveChannel::kFeatures, "/uno/features", "foxglove.ImageAnnotations", kImageAnnotationsSchema},
      {FoxgloveChannel::kCalibration, "/uno/camera_info", "foxglove.CameraCalibration", kCameraCalibrationSchema},
      {FoxgloveChannel::kStages, "/uno/stages", "uno.StageTimes", kStageTimesSchema},
  };
  static_assert(std::size(kChannels) == kFoxgloveChannelCount);
  return kChannels;
}

}  // namespace uno::io
