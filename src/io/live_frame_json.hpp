// The live view's frame channels as JSON (Foxglove's JSON encoding of its
// well-known schemas: bytes fields in base64): the downsampled image
// (foxglove.RawImage, mono8), the tracked features over it
// (foxglove.ImageAnnotations), the calibration of that image
// (foxglove.CameraCalibration) and the stage times (uno.StageTimes).
// Texts go into caller buffers; each formatter returns the length, 0 if
// it does not fit.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string_view>

#include "io/live_frame.hpp"
#include "uno/camera/camera.hpp"
#include "uno/odometry.hpp"
#include "uno/stage_profile.hpp"

namespace uno::io {

extern const std::string_view kRawImageSchema;           // foxglove.RawImage
extern const std::string_view kImageAnnotationsSchema;   // foxglove.ImageAnnotations
extern const std::string_view kCameraCalibrationSchema;  // foxglove.CameraCalibration
extern const std::string_view kStageTimesSchema;         // uno.StageTimes

// The image's frame: uno's camera (optical axes), as the calibration says.
inline constexpr std::string_view kCameraFrameId = "camera";

// Text bytes of the largest image message (base64 of the pixels and the fields).
inline constexpr std::size_t kRawImageTextBytes =
    (static_cast<std::size_t>(kLiveImageMaxWidth) * kLiveImageMaxHeight + 2) / 3 * 4 + 256;
// Two point lists of at most kMaxLiveFeatures points of at most ~28 characters.
inline constexpr std::size_t kAnnotationsTextBytes = kMaxLiveFeatures * 28 + 512;
inline constexpr std::size_t kCalibrationTextBytes = 2048;

// A pinhole (+ distortion) calibration of the sent image: K scaled with it.
struct LiveCalibration {
  int width = 0, height = 0;
  const char* distortion_model = "plumb_bob";
  std::array<double, kMaxDistortionCoeffs> d{};
  std::size_t d_count = 5;
  double fx = 0, fy = 0, cx = 0, cy = 0;
};
LiveCalibration scaled_calibration(const CameraIntrinsics& camera, LiveImageSize image);

std::size_t format_raw_image(std::uint64_t t_ns, LiveImageSize size, std::span<const std::uint8_t> pixels, char* out,
                             std::size_t capacity);
// Features in source pixels, drawn on an image scaled by (scale_x, scale_y):
// tracks with a landmark in green, the others in orange.
std::size_t format_image_annotations(std::uint64_t t_ns, std::span<const TrackedFeature> features, double scale_x,
                                     double scale_y, char* out, std::size_t capacity);
std::size_t format_camera_calibration(std::uint64_t t_ns, const LiveCalibration& calibration, char* out,
                                      std::size_t capacity);

// Mean CPU ms per frame of each stage over the frames since the last
// sample (the differences of StageProfile's totals): what `uno run --stats`
// prints as ms/frame, over a moving window.
struct StageTimesSample {
  std::uint64_t t_ns = 0;
  std::uint64_t index = 0;   // the frame
  std::uint64_t frames = 0;  // frames in the window
  std::size_t tracked = 0, landmarks = 0;
  std::array<double, kVoStageCount> ms_per_frame{};
};
StageTimesSample stage_times_since(const StageProfile& before, std::uint64_t frames_before, const LiveFrame& frame);
std::size_t format_stage_times(const StageTimesSample& sample, char* out, std::size_t capacity);

}  // namespace uno::io
