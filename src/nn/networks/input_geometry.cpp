#include "nn/networks/input_geometry.hpp"

namespace uno::nn::networks {

InputGeometry choose_input_geometry(std::int32_t frame_width, std::int32_t frame_height, std::int64_t target_pixels,
                                    std::int32_t multiple) {
  InputGeometry g;
  if (frame_width <= 0 || frame_height <= 0 || target_pixels <= 0 || multiple <= 0) return g;
  // Integer search instead of sqrt: the same factor on every platform.
  const std::int64_t pixels = std::int64_t{frame_width} * frame_height;
  std::int32_t f = 1;
  // Round to nearest: step up while (f + 1/2)^2 * target < pixels.
  while ((2 * f + 1) * std::int64_t{2 * f + 1} * target_pixels < 4 * pixels) ++f;
  g.factor = f;
  const std::int32_t w = frame_width / f;
  const std::int32_t h = frame_height / f;
  g.width = w / multiple * multiple;
  g.height = h / multiple * multiple;
  g.crop_x = (w - g.width) / 2;
  g.crop_y = (h - g.height) / 2;
  return g;
}

InputIntrinsics scale_intrinsics(const InputGeometry& g, const InputIntrinsics& frame) {
  const double f = g.factor;
  const double half = (f - 1.0) / 2.0;
  return {frame.fx / f, frame.fy / f, (frame.cx - half) / f - g.crop_x, (frame.cy - half) / f - g.crop_y};
}

}  // namespace uno::nn::networks
