// Conversion of decoded PNG rows to 8-bit grey.
//
// Colour uses the BT.601 luma weights in 8-bit fixed point,
// (77 R + 150 G + 29 B + 128) >> 8: integer arithmetic, so every
// architecture gives the same grey for the same file. The weights sum to
// 256, so white stays 255 (and the sum fits easily in 32 bits).
// Alpha is dropped (the scene behind a transparent pixel is unknown, and
// compositing on a background would invent it). 16-bit samples are reduced
// by >> 8, i.e. their most significant (first, PNG is big-endian) byte.
#pragma once

#include <cstdint>

namespace uno::io {

constexpr std::uint32_t kLumaWeightR = 77;
constexpr std::uint32_t kLumaWeightG = 150;
constexpr std::uint32_t kLumaWeightB = 29;
constexpr std::uint32_t kLumaShift = 8;
constexpr std::uint32_t kLumaRounding = 1u << (kLumaShift - 1);
static_assert(kLumaWeightR + kLumaWeightG + kLumaWeightB == (1u << kLumaShift));

inline std::uint8_t luma_bt601(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  const std::uint32_t sum = kLumaWeightR * r + kLumaWeightG * g + kLumaWeightB * b + kLumaRounding;
  return static_cast<std::uint8_t>(sum >> kLumaShift);
}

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
