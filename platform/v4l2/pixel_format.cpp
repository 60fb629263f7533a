#include "v4l2/pixel_format.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace uno::platform {
namespace {

struct FormatName {
  CapturePixelFormat format;
  std::uint32_t code;
  const char* name;
};

constexpr std::array<FormatName, 4> kFormats = {{
    {CapturePixelFormat::kGrey, fourcc('G', 'R', 'E', 'Y'), "GREY"},
    {CapturePixelFormat::kYuyv, fourcc('Y', 'U', 'Y', 'V'), "YUYV"},
    {CapturePixelFormat::kNv12, fourcc('N', 'V', '1', '2'), "NV12"},
    {CapturePixelFormat::kMjpeg, fourcc('M', 'J', 'P', 'G'), "MJPG"},
}};

const FormatName& entry(CapturePixelFormat format) {
  for (const FormatName& f : kFormats) {
    if (f.format == format) return f;
  }
  return kFormats[0];
}

}  // namespace

std::uint32_t fourcc_of(CapturePixelFormat format) { return entry(format).code; }
const char* to_string(CapturePixelFormat format) { return entry(format).name; }

std::optional<CapturePixelFormat> format_of_fourcc(std::uint32_t code) {
  for (const FormatName& f : kFormats) {
    if (f.code == code) return f.format;
  }
  return std::nullopt;
}

std::string fourcc_text(std::uint32_t code) {
  std::string text;
  for (int shift = 0; shift < 32; shift += 8) {
    const char c = static_cast<char>((code >> shift) & 0xffU);
    text += std::isprint(static_cast<unsigned char>(c)) ? c : '?';
  }
  // Fourccs shorter than four letters are padded with spaces ("Y16 ").
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

std::optional<CapturePixelFormat> parse_pixel_format(const std::string& text) {
  std::string upper = text;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (upper == "MJPEG" || upper == "GRAY") upper = upper == "MJPEG" ? "MJPG" : "GREY";
  for (const FormatName& f : kFormats) {
    if (upper == f.name) return f.format;
  }
  return std::nullopt;
}

}  // namespace uno::platform
