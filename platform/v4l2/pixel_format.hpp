// The camera pixel formats uno converts to 8-bit grey, and their V4L2
// fourcc codes (computed here, so that this header needs no Linux header).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace uno::platform {

enum class CapturePixelFormat {
  kGrey,   // 8-bit luma: copied
  kYuyv,   // packed 4:2:2, Y0 U Y1 V: every other byte
  kNv12,   // planar 4:2:0, a full-resolution Y plane then interleaved UV
  kMjpeg,  // motion JPEG: decoded with libjpeg-turbo (luma only)
};

constexpr std::uint32_t fourcc(char a, char b, char c, char d) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(a)) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(b)) << 8) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(c)) << 16) |
         (static_cast<std::uint32_t>(static_cast<unsigned char>(d)) << 24);
}

std::uint32_t fourcc_of(CapturePixelFormat format);
std::optional<CapturePixelFormat> format_of_fourcc(std::uint32_t code);
// "GREY", "YUYV", "NV12", "MJPG": the fourcc as text (any code, for listings).
std::string fourcc_text(std::uint32_t code);
const char* to_string(CapturePixelFormat format);
// Parses GREY|YUYV|NV12|MJPG (MJPEG accepted too), case-insensitive.
std::optional<CapturePixelFormat> parse_pixel_format(const std::string& text);

}  // namespace uno::platform
