#include "capture/grey_conversion.hpp"

#include <algorithm>
#include <cstring>

#include "uno/luma.hpp"

namespace uno::platform {

void grey_from_grey(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  const auto row_bytes = static_cast<std::size_t>(width);
  if (row_bytes == 0) return;  // nothing to copy; dst may then be null, which memcpy must never get
  for (int y = 0; y < height; ++y) std::memcpy(dst + y * row_bytes, src + y * bytes_per_line, row_bytes);
}

void grey_from_yuyv(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = src + y * bytes_per_line;
    std::uint8_t* out = dst + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x) out[x] = in[2 * x];
  }
}

void grey_from_uyvy(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = src + y * bytes_per_line;
    std::uint8_t* out = dst + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x) out[x] = in[2 * x + 1];
  }
}

namespace {

constexpr int kBytesPerRgbPixel = 3;

// red_at: the byte of red in a pixel (0 for R, G, B; 2 for B, G, R).
void grey_from_24bit(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst,
                     int red_at) {
  const int blue_at = 2 - red_at;
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = src + y * bytes_per_line;
    std::uint8_t* out = dst + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x, in += kBytesPerRgbPixel) {
      out[x] = luma_bt601(in[red_at], in[1], in[blue_at]);
    }
  }
}

}  // namespace

void grey_from_rgb_bytes(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  grey_from_24bit(src, bytes_per_line, width, height, dst, 0);
}

void grey_from_bgr_bytes(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  grey_from_24bit(src, bytes_per_line, width, height, dst, 2);
}

void grey_from_nv12(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  // The Y plane of NV12 is a GREY image with the same line pitch.
  grey_from_grey(src, bytes_per_line, width, height, dst);
}

std::size_t grey_source_bytes(std::size_t bytes_per_line, std::size_t row_bytes, int height) {
  if (height <= 0) return 0;
  // The last row needs only its pixels, but drivers fill whole lines: ask
  // for whole lines, which every sane driver's sizeimage covers. A line
  // shorter than its pixels (a driver's wrong bytesperline) must still not
  // let the last row's pixels run past the buffer.
  const auto rows = static_cast<std::size_t>(height);
  const std::size_t last_row_end = bytes_per_line * (rows - 1) + row_bytes;
  return std::max(bytes_per_line * rows, last_row_end);
}

}  // namespace uno::platform
