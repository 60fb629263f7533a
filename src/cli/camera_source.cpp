#include "cli/camera_source.hpp"

#include <cstdlib>
#include <filesystem>

#include "cli/args.hpp"
#include "io/image_limits.hpp"
#include "uno/tools/calibration_io.hpp"
#if defined(UNO_HAVE_V4L2) || defined(UNO_HAVE_LIBCAMERA)
#include "capture/default_camera.hpp"
#endif
#ifdef UNO_HAVE_V4L2
#include "v4l2/v4l2_source.hpp"
#endif
#ifdef UNO_HAVE_LIBCAMERA
#include "libcamera/libcamera_loader.hpp"
#endif

namespace uno::cli {
namespace {

constexpr const char* kV4l2Prefix = "/dev/video";
// Kept here too (not only in platform/libcamera), so that a build without
// libcamera still recognises the spec and says what it lacks.
constexpr const char* kLibcameraSpecPrefix = "libcamera:";
// A frame rate above this is a typo, not a camera.
constexpr long kMaxFramesPerSecond = 1000;

bool is_libcamera_spec(const std::string& spec) { return spec.rfind(kLibcameraSpecPrefix, 0) == 0; }

#if defined(UNO_HAVE_V4L2) || defined(UNO_HAVE_LIBCAMERA)
Result<ImageSize> parse_size(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) {
    return usage_error("option '--size' expects WIDTHxHEIGHT (e.g. 640x480), got '" + text + "'");
  }
  auto width = parse_integer("--size", text.substr(0, x), 1, io::kMaxImageSidePx);
  if (!width) return width.error();
  auto height = parse_integer("--size", text.substr(x + 1), 1, io::kMaxImageSidePx);
  if (!height) return height.error();
  return ImageSize{static_cast<int>(*width), static_cast<int>(*height)};
}

// The calibration of a camera source that delivers `size`: --calib (which
// must be of that size, `use_calibration` installs it) or the pinhole guess
// with its warning.
template <typename UseCalibration>
Result<OpenedSource> with_calibration(std::unique_ptr<FrameSource> source, ImageSize size,
                                      UseCalibration use_calibration, const std::string& spec,
                                      const SourceOptions& options) {
  OpenedSource opened;
  if (options.calib_path.empty()) {
    opened.warning = platform::default_camera_warning(spec);
  } else {
    auto camera = load_calibration(options.calib_path, size);
    if (!camera) return camera.error();
    UNO_TRY(use_calibration(*source, *camera));
  }
  opened.source = std::move(source);
  return opened;
}
#endif

#ifdef UNO_HAVE_V4L2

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
    auto fps = parse_integer("--fps", camera.fps, 1, kMaxFramesPerSecond);
    if (!fps) return fps.error();
    request.frames_per_second = static_cast<int>(*fps);
  }
  return request;
}

Result<OpenedSource> open_v4l2(const std::string& spec, const SourceOptions& options) {
  auto request = v4l2_request(spec, options.camera);
  if (!request) return request.error();
  auto source = platform::V4l2Source::open(*request);
  if (!source) return source.error();
  const auto& format = (*source)->format();
  auto use_calibration = [](FrameSource& opened, const Camera& camera) {
    return static_cast<platform::V4l2Source&>(opened).use_calibration(camera);
  };
  return with_calibration(std::move(*source), ImageSize{format.width, format.height}, use_calibration, spec, options);
}
#else
Result<OpenedSource> open_v4l2(const std::string& spec, const SourceOptions&) {
  return usage_error("camera source '" + spec + "': this build of uno has no V4L2 support (Linux, -DUNO_WITH_V4L2=ON)");
}
#endif

#ifdef UNO_HAVE_LIBCAMERA
Result<OpenedSource> open_libcamera(const std::string& spec, const SourceOptions& options) {
  platform::LibcameraRequest request;
  request.camera = spec.substr(std::string(kLibcameraSpecPrefix).size());
  if (request.camera.empty()) return usage_error("camera source 'libcamera:' names no camera (libcamera:0, or libcamera:ID; `uno cameras`)");
  request.pixel_format = options.camera.pixel_format;  // libcamera's names; the adapter checks them
  request.stop_on_signals = true;  // Ctrl-C ends a camera run cleanly; open_source runs before any thread
  if (!options.camera.size.empty()) {
    auto size = parse_size(options.camera.size);
    if (!size) return size.error();
    request.size = *size;
  }
  if (!options.camera.fps.empty()) return usage_error("option '--fps' is for V4L2 cameras only (libcamera picks the rate)");
  auto plugin = platform::libcamera_plugin();
  if (!plugin) return plugin.error();
  auto source = (*plugin)->open(request);
  if (!source) return source.error();
  // Say so when grey is computed rather than read out: a camera with a
  // luma format would be cheaper, and colour weights are a choice.
  const auto& format = (*plugin)->format(**source);
  const std::string note = format.computed_grey ? "camera " + spec + " offers no luma format, uno computes grey from " +
                                                      format.pixel_format + " (integer BT.601 weights)"
                                                : std::string();
  auto opened = with_calibration(std::move(*source), ImageSize{format.width, format.height}, (*plugin)->use_calibration,
                                 spec, options);
  if (opened && !note.empty()) opened->warning = opened->warning.empty() ? note : note + "; " + opened->warning;
  return opened;
}
#else
Result<OpenedSource> open_libcamera(const std::string& spec, const SourceOptions&) {
  return usage_error("camera source '" + spec + "': this build of uno has no libcamera support (-DUNO_WITH_LIBCAMERA=ON, libcamera-dev)");
}
#endif

}  // namespace

bool is_camera_spec(const std::string& spec) {
  // A character device too: udev's stable names (/dev/v4l/by-id/...) are
  // symlinks to the videoN nodes.
  std::error_code ec;
  return spec.rfind(kV4l2Prefix, 0) == 0 || is_libcamera_spec(spec) || (!spec.empty() && std::filesystem::is_character_file(spec, ec));
}

std::vector<OptionSpec> with_camera_options(std::vector<OptionSpec> specs) {
  for (const char* name : {"--pixel-format", "--size", "--fps"}) specs.push_back({name, true});
  return specs;
}

void read_camera_options(const ParsedArgs& parsed, SourceOptions& options) {
  options.camera.pixel_format = parsed.get("--pixel-format").value_or("");
  options.camera.size = parsed.get("--size").value_or("");
  options.camera.fps = parsed.get("--fps").value_or("");
}

Result<OpenedSource> open_camera(const std::string& spec, const SourceOptions& options) {
  if (is_libcamera_spec(spec)) return open_libcamera(spec, options);
  return open_v4l2(spec, options);
}

}  // namespace uno::cli
