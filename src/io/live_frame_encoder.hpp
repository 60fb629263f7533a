// LiveFrameEncoder: a frame copy (live_frame.hpp) to the four messages of
// the image channels (foxglove_channels.hpp): the downsampled image, the
// tracked features over it, its calibration and the stage times since the
// previous frame encoded. One encoder serves the live view's sender thread
// and the MCAP file's writer: the same texts in both. Every buffer is sized
// by the constructor; encode() allocates nothing. One thread at a time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "io/live_frame.hpp"
#include "io/live_frame_json.hpp"
#include "uno/camera/camera.hpp"
#include "uno/stage_profile.hpp"

namespace uno::io {

// One channel's newest text, in a buffer sized once.
struct EncodedMessage {
  std::vector<char> text;
  std::size_t bytes = 0;  // 0: none (nothing yet, or it did not fit)
  std::uint64_t t_ns = 0;
  std::span<const char> view() const { return {text.data(), bytes}; }
};

class LiveFrameEncoder {
 public:
  // camera: the frames' (the sent image's size and calibration). The
  // calibration message is ready (stamped 0) before the first encode().
  explicit LiveFrameEncoder(const CameraIntrinsics& camera);

  void encode(const LiveFrame& frame);

  const EncodedMessage& image() const { return image_; }
  const EncodedMessage& features() const { return features_; }
  const EncodedMessage& calibration() const { return calibration_; }
  const EncodedMessage& stages() const { return stages_; }

 private:
  LiveImageSize image_size_;
  LiveCalibration camera_info_;
  std::vector<std::uint8_t> image_px_;      // the downsampled image
  std::vector<std::uint32_t> column_sums_;  // downsample() scratch
  StageProfile stages_before_{};            // the previous frame's profile (stage times are differences)
  std::uint64_t frames_before_ = 0;         // and its frame count
  EncodedMessage image_, features_, calibration_, stages_;
};

}  // namespace uno::io
