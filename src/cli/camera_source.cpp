#include "cli/camera_source.hpp"

#include <cstdlib>
#include <filesystem>

#include "uno/calibration_io.hpp"
#ifdef UNO_HAVE_V4L2
#include "v4l2/default_camera.hpp"
#include "v4l2/v4l2_source.hpp"
#endif

namespace uno::cli {
namespace {

constexpr const char* kV4l2Prefix = "/dev/video";
// A frame rate above this is a typo, not a camera.
constexpr long kMaxFramesPerSecond = 1000;

#ifdef UNO_HAVE_V4L2
Result<ImageSize> parse_size(const std::string& text) {
  const auto x = text.find('x');
  char* end = nullptr;
  const long w = x == std::string::npos ? 0 : std::strtol(text.c_str(), &end, 10);
  const bool w_ok = x != std::string::npos && end == text.c_str() + x;
  const long h = w_ok ? std::strtol(text.c_str() + x + 1, &end, 10) : 0;
  if (!w_ok || *end != '\0' || w <= 0 || h <= 0) return usage_error("option '--size' expects WIDTHxHEIGHT (e.g. 640x480), got '" + text + "'");
  return ImageSize{static_cast<int>(w), static_cast<int>(h)};
}

Result<platform::V4l2Request> v4l2_request(const std::string& spec, const CameraOptions& camera) {
  platform::V4l2Request request;
  request.device = spec;
  request.stop_on_signals = true;  // Ctrl-C ends a camera run cleanly; open_source runs before any thread
  if (!camera.pixel_format.empty()) {
    request.format = platform::parse_pixel_format(camera.pixel_format);
    if (!request.format) return usage_error("option '--pixel-format' expects GREY, YUYV, NV12 or MJPG, got '" + camera.pixel_format + "'");
  }
  if (!camera.size.empty()) {
    auto size = parse_size(camera.size);
    if (!size) return size.error();
    request.size = *size;
  }
  if (!camera.fps.empty()) {
    auto fps = parse_count("--fps", camera.fps);
    if (!fps) return fps.error();
    if (*fps < 1 || *fps > kMaxFramesPerSecond) return usage_error("option '--fps' must be 1.." + std::to_string(kMaxFramesPerSecond));
    request.frames_per_second = static_cast<int>(*fps);
  }
  return request;
}
#endif

}  // namespace

bool is_camera_spec(const std::string& spec) {
  // A character device too: udev's stable names (/dev/v4l/by-id/...) are
  // symlinks to the videoN nodes.
  std::error_code ec;
  return spec.rfind(kV4l2Prefix, 0) == 0 || (!spec.empty() && std::filesystem::is_character_file(spec, ec));
}

void read_camera_options(const ParsedArgs& parsed, SourceOptions& options) {
  options.camera.pixel_format = parsed.get("--pixel-format").value_or("");
  options.camera.size = parsed.get("--size").value_or("");
  options.camera.fps = parsed.get("--fps").value_or("");
}

#ifdef UNO_HAVE_V4L2
Result<OpenedSource> open_camera(const std::string& spec, const SourceOptions& options) {
  auto request = v4l2_request(spec, options.camera);
  if (!request) return request.error();
  auto source = platform::V4l2Source::open(*request);
  if (!source) return source.error();
  OpenedSource opened;
  if (options.calib_path.empty()) {
    opened.warning = platform::default_camera_warning(spec);
  } else {
    const auto& format = (*source)->format();
    auto camera = load_calibration(options.calib_path, ImageSize{format.width, format.height});
    if (!camera) return camera.error();
    UNO_TRY((*source)->use_calibration(*camera));
  }
  opened.source = std::move(*source);
  return opened;
}
#else
Result<OpenedSource> open_camera(const std::string& spec, const SourceOptions&) {
  return usage_error("camera source '" + spec + "': this build of uno has no V4L2 support (Linux, -DUNO_WITH_V4L2=ON)");
}
#endif

}  // namespace uno::cli
