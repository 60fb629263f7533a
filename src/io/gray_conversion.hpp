// Conversion of decoded PNG rows to 8-bit grey.
//
// Colour goes through uno's one luma conversion (uno/luma.hpp).
// Alpha is dropped (the scene behind a transparent pixel is unknown, and
// compositing on a background would invent it). 16-bit samples are reduced
// by >> 8, i.e. their most significant (first, PNG is big-endian) byte.
#pragma once

#include <cstdint>

#include "uno/luma.hpp"

namespace uno::io {

// One row of interleaved samples -> grey. channels: 1 grey, 2 grey+alpha,
// 3 RGB, 4 RGBA; bytes_per_sample: 1 or 2 (big-endian 16-bit).
inline void row_to_gray(const std::uint8_t* src, int width, int channels, int bytes_per_sample,
                        std::uint8_t* gray) {
  const int pixel_stride = channels * bytes_per_sample;
  if (channels <= 2) {
    for (int x = 0; x < width; ++x) gray[x] = src[x * pixel_stride];
    return;
  }
  for (int x = 0; x < width; ++x) {
    const std::uint8_t* px = src + x * pixel_stride;
    gray[x] = luma_bt601(px[0], px[bytes_per_sample], px[2 * bytes_per_sample]);
  }
}

}  // namespace uno::io
