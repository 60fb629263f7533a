#include "v4l2/format_negotiation.hpp"

#include <algorithm>
#include <array>

namespace uno::platform {
namespace {

constexpr std::array<CapturePixelFormat, 4> kPreference = {CapturePixelFormat::kGrey, CapturePixelFormat::kNv12,
                                                           CapturePixelFormat::kYuyv, CapturePixelFormat::kMjpeg};

bool offers(const std::vector<OfferedFormat>& offered, CapturePixelFormat format) {
  return std::any_of(offered.begin(), offered.end(),
                     [format](const OfferedFormat& f) { return f.fourcc == fourcc_of(format); });
}

}  // namespace

std::string offered_formats_text(const std::vector<OfferedFormat>& offered) {
  if (offered.empty()) return "no capture format at all";
  std::string text;
  for (const OfferedFormat& f : offered) {
    if (!text.empty()) text += ", ";
    text += fourcc_text(f.fourcc);
    if (!f.description.empty()) text += " (" + f.description + ")";
  }
  return text;
}

Result<CapturePixelFormat> choose_pixel_format(const std::vector<OfferedFormat>& offered,
                                               std::optional<CapturePixelFormat> requested, const std::string& device) {
  if (requested) {
    if (offers(offered, *requested)) return *requested;
    return usage_error("camera " + device + " does not offer the pixel format " + to_string(*requested) +
                       "; it offers: " + offered_formats_text(offered));
  }
  for (CapturePixelFormat format : kPreference) {
    if (offers(offered, format)) return format;
  }
  return input_error("camera " + device + " offers none of the pixel formats uno converts (GREY, NV12, YUYV, MJPG); it offers: " +
                     offered_formats_text(offered));
}

}  // namespace uno::platform
