// Conversion of decoded PNG rows to 8-bit grey.
//
// Colour goes through uno's one luma conversion (uno/luma.hpp).
// Alpha is dropped (the scene behind a transparent pixel is unknown, and
// compositing on a background would invent it). 16-bit samples holding
// `sample_bits`-bit data (8..16) are reduced by >> (sample_bits - 8),
// saturated at 255: with 16 that is their most significant (first, PNG is
// big-endian) byte; a 12-bit camera's samples need 12 to use all 256
// levels (see README.md, "16-bit images").
#pragma once

#include <cstdint>

#include "uno/luma.hpp"

namespace uno::io {

// The bits of a full-range 16-bit sample: reduced to its first byte.
inline constexpr int kFullSampleBits = 16;

// One sample -> 8 bits: an 8-bit sample as it is, a big-endian 16-bit one
// shifted right by `shift_16bit` and saturated.
inline std::uint8_t sample_to_8bit(const std::uint8_t* sample, int bytes_per_sample, int shift_16bit) {
  if (bytes_per_sample == 1) return sample[0];
  const unsigned value = ((static_cast<unsigned>(sample[0]) << 8) | sample[1]) >> shift_16bit;
  return static_cast<std::uint8_t>(value > 255u ? 255u : value);
}

// One row of interleaved samples -> grey. channels: 1 grey, 2 grey+alpha,
// 3 RGB, 4 RGBA; bytes_per_sample: 1 or 2 (big-endian 16-bit), whose
// samples hold `sample_bits` bits (8..16).
inline void row_to_gray(const std::uint8_t* src, int width, int channels, int bytes_per_sample, int sample_bits,
                        std::uint8_t* gray) {
  const int pixel_stride = channels * bytes_per_sample;
  const int shift = sample_bits - 8;
  if (channels <= 2) {
    for (int x = 0; x < width; ++x) gray[x] = sample_to_8bit(src + x * pixel_stride, bytes_per_sample, shift);
    return;
  }
  for (int x = 0; x < width; ++x) {
    const std::uint8_t* px = src + x * pixel_stride;
    gray[x] = luma_bt601(sample_to_8bit(px, bytes_per_sample, shift),
                         sample_to_8bit(px + bytes_per_sample, bytes_per_sample, shift),
                         sample_to_8bit(px + 2 * bytes_per_sample, bytes_per_sample, shift));
  }
}

}  // namespace uno::io
