#include "io/live_frame_encoder.hpp"

#include <algorithm>

namespace uno::io {
namespace {

constexpr std::size_t kStageTimesTextBytes = 512;  // ~300-400 characters

}  // namespace

LiveFrameEncoder::LiveFrameEncoder(const CameraIntrinsics& camera)
    : image_size_(live_image_size(camera.width, camera.height)), camera_info_(scaled_calibration(camera, image_size_)) {
  image_px_.resize(static_cast<std::size_t>(image_size_.width) * static_cast<std::size_t>(image_size_.height));
  column_sums_.resize(static_cast<std::size_t>(std::max(camera.width, 0)));
  image_.text.resize(kRawImageTextBytes);
  features_.text.resize(kAnnotationsTextBytes);
  calibration_.text.resize(kCalibrationTextBytes);
  stages_.text.resize(kStageTimesTextBytes);
  calibration_.bytes = format_camera_calibration(0, camera_info_, calibration_.text.data(), calibration_.text.size());
}

void LiveFrameEncoder::encode(const LiveFrame& frame) {
  const auto t_ns = static_cast<std::uint64_t>(frame.t_ns < 0 ? 0 : frame.t_ns);
  downsample(frame.pixels, frame.width, frame.height, image_size_, column_sums_, image_px_);
  image_.bytes = format_raw_image(t_ns, image_size_, image_px_, image_.text.data(), image_.text.size());
  features_.bytes = format_image_annotations(t_ns, std::span(frame.features.data(), frame.feature_count),
                                             static_cast<double>(image_size_.width) / frame.width,
                                             static_cast<double>(image_size_.height) / frame.height,
                                             features_.text.data(), features_.text.size());
  calibration_.bytes = format_camera_calibration(t_ns, camera_info_, calibration_.text.data(),
                                                 calibration_.text.size());
  stages_.bytes = format_stage_times(stage_times_since(stages_before_, frames_before_, frame), stages_.text.data(),
                                     stages_.text.size());
  stages_before_ = frame.stages;
  frames_before_ = frame.frames;
  image_.t_ns = features_.t_ns = calibration_.t_ns = stages_.t_ns = t_ns;
}

}  // namespace uno::io
