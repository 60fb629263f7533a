// ImageListSource: a FrameSource replaying a list of (time, image file),
// the common core of every dataset layout.
//
// Every frame is decoded into the same Image, reserved for the camera's
// size at construction, so that next() allocates nothing once the decoder
// has seen the first frame. Each decoded frame must have the calibrated
// size: a dataset whose images disagree with its calibration fails on the
// frame that disagrees, naming it. 16-bit frames are scaled to 8 bits as
// the first frame's sample bits say (src/io/README.md, "16-bit images").
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/image.hpp"
#include "uno/result.hpp"
#include "uno/time.hpp"

namespace uno::dataset {

struct ImageEntry {
  TimeNs t_ns = 0;
  std::string path;
};

class ImageListSource final : public FrameSource {
 public:
  // Errors (kInput) for an empty list or times that do not strictly
  // increase. Readers check their files line by line first, so that their
  // errors can name the line; this check guards every other caller.
  static Result<std::unique_ptr<ImageListSource>> create(const Camera& camera, std::vector<ImageEntry> frames,
                                                         std::string description);

  SourceMode mode() const override { return SourceMode::kReplay; }
  const Camera& camera() const override { return camera_; }
  std::string describe() const override { return description_; }
  std::optional<std::uint64_t> frame_count() const override { return frames_.size(); }

  // A frame that fails to decode or has the wrong size is consumed: the
  // next call continues with the following frame.
  Result<std::optional<Frame>> next() override;

  const std::vector<ImageEntry>& frames() const { return frames_; }

 private:
  ImageListSource(const Camera& camera, std::vector<ImageEntry> frames, std::string description, int sample_bits);

  Camera camera_;
  std::vector<ImageEntry> frames_;
  std::string description_;
  int sample_bits_;  // of 16-bit PNG frames, from the first (read_sample_bits)
  std::size_t next_index_ = 0;
  Image image_;
};

}  // namespace uno::dataset
