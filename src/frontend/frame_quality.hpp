// FrameQuality: whether a frame is worth tracking, measured cheaply on two
// coarse pyramid levels (a few thousand pixels, integer sums), and
// FrameQualityGate, which judges a frame against the recent good ones.
//
// Three numbers per frame:
//   mean_grey        exposure (level `coarse`);
//   texture          mean |horizontal| + |vertical| neighbour difference on
//                    the coarse level, in 1/16 grey: a black or fogged-out
//                    frame has next to none;
//   sharpness        the same on the fine level divided by the coarse one,
//                    in 1/1024: blur removes the fine level's detail first,
//                    so a blurred frame's ratio drops while the scene's
//                    content (which sets both) cancels out.
// The gate compares a frame with a running reference of the frames it
// accepted, not with fixed values: what is sharp or bright depends on the
// camera and the scene, what changes abruptly between frames does not.
#pragma once

#include <cstdint>

#include "frontend/image_pyramid.hpp"

namespace uno {

struct FrameQuality {
  std::int32_t mean_grey = 0;
  std::int32_t texture_q4 = 0;     // 1/16 grey per pixel, coarse level
  std::int32_t sharpness_q10 = 0;  // fine texture / coarse texture, 1/1024
};

// Levels 1 and 3 (or the deepest there is): under 30 k pixels at 640x480.
FrameQuality measure_frame_quality(const ImagePyramid& pyramid);

enum class FrameVerdict : std::uint8_t {
  kUsable,
  kExposureJump,  // usable after a global gain and bias (see exposure_gain)
  kUnusable,      // blurred, black, without texture or all noise: not tracked
};
const char* to_string(FrameVerdict verdict);

// After this many unusable frames in a row the reference is what is wrong:
// one burst of noise or a flash moved it, or the scene itself changed (a
// plain wall after a textured room), and no frame would ever match it
// again. Longer than the stretches the odometry bridges (12 predicted
// frames), so that a blackout or blur it waits out keeps the reference.
inline constexpr int kReanchorFrames = 16;

class FrameQualityGate {
 public:
  void reset() {
    have_reference_ = false;
    unusable_run_ = 0;
  }
  // Judges `q` against the reference; the first frame after reset() is usable.
  FrameVerdict judge(const FrameQuality& q) const;
  // judge() for the stream's next frame: after kReanchorFrames unusable
  // frames in a row, a frame above the absolute texture floor starts the
  // gate again (reset) and is usable.
  FrameVerdict judge_next(const FrameQuality& q);
  // The frame was tracked: it moves the reference (only frames judged kUsable).
  void accept(const FrameQuality& q);
  // For a kExposureJump frame: grey' = (gain_q8 * grey) / 256 + bias, which
  // maps its mean and texture onto the reference's.
  void exposure_map(const FrameQuality& q, std::int32_t* gain_q8, std::int32_t* bias_grey) const;

 private:
  bool have_reference_ = false;
  int unusable_run_ = 0;
  FrameQuality reference_;
};

}  // namespace uno
