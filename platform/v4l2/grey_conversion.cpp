#include "v4l2/grey_conversion.hpp"

#include <cstring>

namespace uno::platform {

void grey_from_grey(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  const auto row_bytes = static_cast<std::size_t>(width);
  for (int y = 0; y < height; ++y) std::memcpy(dst + y * row_bytes, src + y * bytes_per_line, row_bytes);
}

void grey_from_yuyv(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* in = src + y * bytes_per_line;
    std::uint8_t* out = dst + static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
    for (int x = 0; x < width; ++x) out[x] = in[2 * x];
  }
}

void grey_from_nv12(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst) {
  // The Y plane of NV12 is a GREY image with the same line pitch.
  grey_from_grey(src, bytes_per_line, width, height, dst);
}

std::size_t grey_source_bytes(std::size_t bytes_per_line, int height) {
  // The last row needs only its pixels, but drivers fill whole lines: ask
  // for whole lines, which every sane driver's sizeimage covers.
  return bytes_per_line * static_cast<std::size_t>(height);
}

}  // namespace uno::platform
