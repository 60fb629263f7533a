// How a camera frame becomes a network input: an integer area-averaging
// factor chosen so the input has about `target_pixels` pixels whatever the
// frame's aspect, then a centred crop to multiples of the network's stride.
// No letterbox (it spends MACs on padding) and no fixed aspect (KITTI's
// 3.3:1 would lose two thirds of its field of view to a 4:3 crop): the
// networks are convolutional up to a grid pool, so any aspect runs on the
// same weights. The intrinsics follow the same map.
#pragma once

#include <cstdint>

namespace uno::nn::networks {

inline constexpr std::int64_t kEncoderTargetPixels = 128 * 96;  // 640 x 480 / 5
// The depth prior's input: a quarter of VGA in each direction, where the
// small network's receptive field covers a fifth of the image width and a
// training step costs an eighth of 320 x 240's.
inline constexpr std::int64_t kDepthTargetPixels = 160 * 120;  // 640 x 480 / 4
inline constexpr std::int32_t kEncoderInputMultiple = 8;

struct InputGeometry {
  std::int32_t factor = 1;  // frame px per input px, in x and y
  std::int32_t crop_x = 0;  // first input column, in downsampled px
  std::int32_t crop_y = 0;
  std::int32_t width = 0;
  std::int32_t height = 0;

  bool valid() const { return width > 0 && height > 0; }
};

// factor = max(1, round(sqrt(frame px / target))); width, height = the
// downsampled size floored to `multiple`, centred.
InputGeometry choose_input_geometry(std::int32_t frame_width, std::int32_t frame_height, std::int64_t target_pixels,
                                    std::int32_t multiple);

// Pinhole intrinsics of the network input, pixel centres at integers:
// input u' covers frame px [f (u' + crop_x), f (u' + crop_x + 1)), so
// u = f u' + f crop_x + (f - 1) / 2.
struct InputIntrinsics {
  double fx = 0.0;
  double fy = 0.0;
  double cx = 0.0;
  double cy = 0.0;
};

InputIntrinsics scale_intrinsics(const InputGeometry& g, const InputIntrinsics& frame);

}  // namespace uno::nn::networks
