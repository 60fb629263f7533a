#include "libcamera/luma_format.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace uno::platform {
namespace {

struct KnownFormat {
  const char* name;
  LumaLayout layout;
};

// In order of preference (bytes per pixel, then conversion cost).
constexpr std::array<KnownFormat, 14> kKnownFormats = {{
    {"R8", LumaLayout::kGrey},
    {"NV12", LumaLayout::kYPlane},
    {"NV21", LumaLayout::kYPlane},
    {"YUV420", LumaLayout::kYPlane},
    {"YVU420", LumaLayout::kYPlane},
    {"NV16", LumaLayout::kYPlane},
    {"NV61", LumaLayout::kYPlane},
    {"YUYV", LumaLayout::kYFirst},
    {"YVYU", LumaLayout::kYFirst},
    {"UYVY", LumaLayout::kYSecond},
    {"VYUY", LumaLayout::kYSecond},
    {"BGR888", LumaLayout::kBytesRgb},
    {"RGB888", LumaLayout::kBytesBgr},
    {"YUV422", LumaLayout::kYPlane},
}};

std::string upper(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return text;
}

LumaFormat make(const KnownFormat& known) {
  const bool computed = known.layout == LumaLayout::kBytesBgr || known.layout == LumaLayout::kBytesRgb;
  return LumaFormat{known.name, known.layout, computed};
}

bool is_offered(const std::vector<std::string>& offered, const std::string& name) {
  return std::find(offered.begin(), offered.end(), name) != offered.end();
}

std::string offer_suffix(const std::vector<std::string>& offered) {
  return offered.empty() ? " (the stream offers no format)" : " (offered: " + offered_names_text(offered) + ")";
}

}  // namespace

std::optional<LumaFormat> luma_format(const std::string& name) {
  for (const KnownFormat& known : kKnownFormats) {
    if (name == known.name) return make(known);
  }
  return std::nullopt;
}

std::string offered_names_text(const std::vector<std::string>& offered) {
  std::string text;
  for (const std::string& name : offered) text += (text.empty() ? "" : ", ") + name;
  return text;
}

Result<LumaFormat> choose_luma_format(const std::vector<std::string>& offered, const std::string& requested,
                                      const std::string& camera) {
  if (!requested.empty()) {
    const std::string name = upper(requested);
    auto format = luma_format(name);
    if (!format) return usage_error("uno does not capture in pixel format '" + requested + "' from libcamera" + offer_suffix(offered));
    if (!is_offered(offered, name)) return usage_error("camera " + camera + " does not offer " + name + offer_suffix(offered));
    return *format;
  }
  for (const KnownFormat& known : kKnownFormats) {
    if (is_offered(offered, known.name)) return make(known);
  }
  return input_error("camera " + camera + " offers none of the pixel formats uno converts to grey" + offer_suffix(offered));
}

}  // namespace uno::platform
