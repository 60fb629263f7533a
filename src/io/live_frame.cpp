#include "io/live_frame.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace uno::io {

void LiveFrame::configure(int image_width, int image_height) {
  width = image_width;
  height = image_height;
  pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
}

bool LiveFrame::copy_image(const ImageView& image) {
  if (image.empty() || image.width != width || image.height != height) return false;
  const auto row_bytes = static_cast<std::size_t>(width);
  for (int y = 0; y < height; ++y)
    std::memcpy(pixels.data() + static_cast<std::size_t>(y) * row_bytes, image.row(y), row_bytes);
  return true;
}

bool LiveFrame::capture(const Frame& frame, const Odometry& odometry) {
  if (!copy_image(frame.image)) return false;
  index = frame.index;
  t_ns = frame.t_ns;
  feature_count = odometry.tracked_features(features);
  stages = odometry.stage_profile();
  frames = odometry.stats().frames;
  return true;
}

LiveImageSize live_image_size(int width, int height) {
  if (width <= 0 || height <= 0) return {};
  const double scale = std::min(
      {1.0, static_cast<double>(kLiveImageMaxWidth) / width, static_cast<double>(kLiveImageMaxHeight) / height});
  return {std::clamp(static_cast<int>(std::lround(width * scale)), 1, kLiveImageMaxWidth),
          std::clamp(static_cast<int>(std::lround(height * scale)), 1, kLiveImageMaxHeight)};
}

// Output pixel o covers source [o * n / out, (o + 1) * n / out): every
// source pixel counts once, and a block is never empty (out <= n).
void downsample(std::span<const std::uint8_t> pixels, int width, int height, LiveImageSize out_size,
                std::span<std::uint32_t> column_sums, std::span<std::uint8_t> out) {
  const auto w = static_cast<std::size_t>(width);
  for (int oy = 0; oy < out_size.height; ++oy) {
    const int y0 = oy * height / out_size.height, y1 = (oy + 1) * height / out_size.height;
    std::fill_n(column_sums.begin(), w, 0u);
    for (int y = y0; y < y1; ++y) {
      const std::uint8_t* row = pixels.data() + static_cast<std::size_t>(y) * w;
      for (std::size_t x = 0; x < w; ++x) column_sums[x] += row[x];
    }
    for (int ox = 0; ox < out_size.width; ++ox) {
      const int x0 = ox * width / out_size.width, x1 = (ox + 1) * width / out_size.width;
      std::uint32_t sum = 0;
      for (int x = x0; x < x1; ++x) sum += column_sums[static_cast<std::size_t>(x)];
      const auto count = static_cast<std::uint32_t>((x1 - x0) * (y1 - y0));
      out[static_cast<std::size_t>(oy) * static_cast<std::size_t>(out_size.width) + static_cast<std::size_t>(ox)] =
          static_cast<std::uint8_t>((sum + count / 2) / count);
    }
  }
}

}  // namespace uno::io
