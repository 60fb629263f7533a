// Ground-truth depth maps on disk: 16-bit grey PNG in millimetres, 0 = no
// surface (the convention of TUM RGB-D and of ../shared/data's depth/).
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "uno/result.hpp"

namespace uno::synthetic {

// Depth beyond 65.534 m saturates; the largest code stays distinct from 0.
inline constexpr std::uint16_t kMaxDepthCodeMm = 65535;

// Metres -> millimetre code, rounded to nearest; 0 (no hit) stays 0.
std::uint16_t depth_to_mm(float depth_m);

Status write_depth_png_mm(const std::string& path, std::span<const float> depth_m, int width, int height);

}  // namespace uno::synthetic
