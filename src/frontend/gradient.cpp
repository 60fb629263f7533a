#include "frontend/gradient.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

#include "frontend/frontend_types.hpp"

namespace uno {
namespace {

// The operator needs a 3x3 neighbourhood.
constexpr int kMinGradientSidePx = 3;

}  // namespace

void scharr_row(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below, int width,
                std::int16_t* gx, std::int16_t* gy) {
  for (int x = 1; x + 1 < width; ++x) {
    const ScharrGradient g = scharr_at(above, row, below, x);
    gx[x] = g.gx;
    gy[x] = g.gy;
  }
  gx[0] = gy[0] = 0;
  if (width > 1) gx[width - 1] = gy[width - 1] = 0;
}

Status GradientImage::configure(int width, int height) {
  if (width < kMinGradientSidePx || height < kMinGradientSidePx || width > kMaxImageWidth ||
      height > kMaxImageHeight) {
    return usage_error("GradientImage: image size " + std::to_string(width) + "x" + std::to_string(height) +
                       " outside 3x3.." + std::to_string(kMaxImageWidth) + "x" + std::to_string(kMaxImageHeight));
  }
  width_ = width;
  height_ = height;
  const std::size_t pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  gx_.assign(pixels, 0);
  gy_.assign(pixels, 0);
  return ok_status();
}

void GradientImage::compute(const ImageView& image) {
  if (image.empty() || image.width != width_ || image.height != height_) std::abort();
  std::fill_n(gx_.begin(), width_, std::int16_t{0});
  std::fill_n(gy_.begin(), width_, std::int16_t{0});
  for (int y = 1; y + 1 < height_; ++y) {
    scharr_row(image.row(y - 1), image.row(y), image.row(y + 1), width_, gx_.data() + index(0, y),
               gy_.data() + index(0, y));
  }
  std::fill_n(gx_.begin() + static_cast<std::ptrdiff_t>(index(0, height_ - 1)), width_, std::int16_t{0});
  std::fill_n(gy_.begin() + static_cast<std::ptrdiff_t>(index(0, height_ - 1)), width_, std::int16_t{0});
}

}  // namespace uno
