// The one colour -> grey conversion of uno: BT.601 luma in 8-bit fixed
// point, (77 R + 150 G + 29 B + 128) >> 8. Integer arithmetic, so every
// architecture gives the same grey for the same pixel; the weights sum to
// 256, so white stays 255 (and the sum fits easily in 32 bits). Shared by
// the image decoders (src/io) and the camera adapters (platform/capture).
#pragma once

#include <cstdint>

namespace uno {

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

}  // namespace uno
