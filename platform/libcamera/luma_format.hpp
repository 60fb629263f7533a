// Which of the pixel formats a libcamera stream offers uno captures in, and
// how its luma is read: a pure function over the names libcamera gives
// (PixelFormat::toString(): "R8", "NV12", "YUYV", "BGR888", ...), so that it
// is tested without a camera. This header names no libcamera header.
//
// Without a request, the format with the fewest bytes per pixel that still
// carries the luma wins, which is also the cheapest conversion: R8 (a copy)
// > the planar YUV formats (their Y plane) > the packed 4:2:2 ones (every
// other byte) > 24-bit RGB (grey from integer weights, the only path that
// computes the luma: vimc's scaler offers nothing else).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "uno/result.hpp"

namespace uno::platform {

// Where the luma of a format sits, i.e. which grey conversion it takes.
enum class LumaLayout {
  kGrey,       // R8: the image is the luma
  kYPlane,     // NV12, NV21, NV16, NV61, YUV420, YVU420: plane 0 is the Y plane
  kYFirst,     // YUYV, YVYU: Y in the even bytes
  kYSecond,    // UYVY, VYUY: Y in the odd bytes
  kBytesBgr,   // libcamera RGB888 (DRM little-endian: bytes B, G, R)
  kBytesRgb,   // libcamera BGR888 (bytes R, G, B)
};

struct LumaFormat {
  std::string name;  // libcamera's name, "NV12"
  LumaLayout layout = LumaLayout::kGrey;
  bool computed = false;  // grey is computed from colour (RGB), not read out
};

// The format uno would capture a named format in; none if it cannot.
std::optional<LumaFormat> luma_format(const std::string& name);

// "R8, NV12, BGR888": what the error messages list.
std::string offered_names_text(const std::vector<std::string>& offered);

// The requested format (by libcamera name, case-insensitive) if offered
// (usage error listing the offer if not, or if uno cannot convert it), else
// the preferred offered one (input error listing the offer if none).
Result<LumaFormat> choose_luma_format(const std::vector<std::string>& offered, const std::string& requested,
                                      const std::string& camera);

}  // namespace uno::platform
