#include "frontend/image_pyramid.hpp"

#include <cstdlib>
#include <cstring>
#include <string>

#include "frontend/kernels/frontend_kernels.hpp"

namespace uno {
namespace {

constexpr int kKernelRadius = 2;
static_assert(kPyramidBorderPx >= kKernelRadius, "the border must cover the kernel");

int next_level_side(int side) { return (side + 1) / 2; }

}  // namespace

int min_pyramid_image_side_px(int levels) {
  int side = kMinPyramidLevelSidePx;
  for (int l = 1; l < levels; ++l) {
    int smaller = 2 * side - 2;
    while (next_level_side(smaller) >= side) --smaller;
    side = smaller + 1;
  }
  return side;
}

Status ImagePyramid::configure(int width, int height, int levels) {
  if (width <= 0 || height <= 0 || width > kMaxImageWidth || height > kMaxImageHeight) {
    return usage_error("ImagePyramid: image size " + std::to_string(width) + "x" + std::to_string(height) +
                       " outside 1x1.." + std::to_string(kMaxImageWidth) + "x" + std::to_string(kMaxImageHeight));
  }
  if (levels < 1 || levels > kMaxPyramidLevels) {
    return usage_error("ImagePyramid: " + std::to_string(levels) + " levels outside 1.." +
                       std::to_string(kMaxPyramidLevels));
  }
  int w = width;
  int h = height;
  for (int l = 0; l < levels; ++l) {
    if (w < kMinPyramidLevelSidePx || h < kMinPyramidLevelSidePx) {
      return usage_error("ImagePyramid: level " + std::to_string(l) + " of a " + std::to_string(width) + "x" +
                         std::to_string(height) + " image would be " + std::to_string(w) + "x" +
                         std::to_string(h) + ", smaller than " + std::to_string(kMinPyramidLevelSidePx) +
                         " px; use fewer levels");
    }
    w = next_level_side(w);
    h = next_level_side(h);
  }
  w = width;
  h = height;
  for (int l = 0; l < kMaxPyramidLevels; ++l) {
    auto& pixels = storage_[static_cast<std::size_t>(l)];
    auto& view = views_[static_cast<std::size_t>(l)];
    if (l >= levels) {
      pixels.clear();
      view = ImageView{};
      continue;
    }
    const int stride = w + 2 * kPyramidBorderPx;
    pixels.assign(static_cast<std::size_t>(stride) * static_cast<std::size_t>(h + 2 * kPyramidBorderPx), 0);
    view = ImageView{nullptr, w, h, stride};
    view.data = interior(l);
    w = next_level_side(w);
    h = next_level_side(h);
  }
  // Columns -2 .. 2 * next_level_side(width) + 1 <= width + 2.
  row_sums_.assign(static_cast<std::size_t>(width + 3 * kKernelRadius + 1), 0);
  levels_ = levels;
  return ok_status();
}

void ImagePyramid::build(const ImageView& image) {
  // A size mismatch means the caller skipped configure() for a new stream:
  // a programming error, reported loudly rather than by reading out of bounds.
  if (levels_ == 0 || image.empty() || image.width != views_[0].width || image.height != views_[0].height) {
    std::abort();
  }
  std::uint8_t* base = interior(0);
  const auto stride = static_cast<std::ptrdiff_t>(views_[0].stride_bytes);
  const auto width = static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y) std::memcpy(base + y * stride, image.row(y), width);
  fill_border(0);
  for (int l = 1; l < levels_; ++l) {
    downsample(l);
    fill_border(l);
  }
}

void ImagePyramid::fill_border(int l) {
  const ImageView& v = views_[static_cast<std::size_t>(l)];
  std::uint8_t* top_left = interior(l);
  const auto stride = static_cast<std::ptrdiff_t>(v.stride_bytes);
  for (int y = 0; y < v.height; ++y) {
    std::uint8_t* row = top_left + y * stride;
    std::memset(row - kPyramidBorderPx, row[0], kPyramidBorderPx);
    std::memset(row + v.width, row[v.width - 1], kPyramidBorderPx);
  }
  const auto full_row = static_cast<std::size_t>(v.stride_bytes);
  std::uint8_t* first = top_left - kPyramidBorderPx;
  std::uint8_t* last = first + (v.height - 1) * stride;
  for (int b = 1; b <= kPyramidBorderPx; ++b) {
    std::memcpy(first - b * stride, first, full_row);
    std::memcpy(last + b * stride, last, full_row);
  }
}

void ImagePyramid::downsample(int dst_level) {
  frontend_kernels::active().downsample(views_[static_cast<std::size_t>(dst_level - 1)],
                                        views_[static_cast<std::size_t>(dst_level)], interior(dst_level),
                                        row_sums_.data());
}

}  // namespace uno
