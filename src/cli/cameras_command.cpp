#include "cli/cameras_command.hpp"

#ifdef UNO_HAVE_V4L2
#include "v4l2/camera_list.hpp"
#endif
#ifdef UNO_HAVE_LIBCAMERA
#include "libcamera/libcamera_loader.hpp"
#endif

namespace uno::cli {
namespace {

#ifdef UNO_HAVE_V4L2
void list_v4l2(std::FILE* out) {
  const auto cameras = platform::list_v4l2_cameras();
  if (cameras.empty()) std::fprintf(out, "no V4L2 cameras found (no V4L2 capture device under /dev)\n");
  for (const auto& camera : cameras) {
    std::fprintf(out, "%s  %s", camera.path.c_str(), camera.card.c_str());
    if (!camera.driver.empty()) std::fprintf(out, "  (driver %s, %s)", camera.driver.c_str(), camera.bus.c_str());
    std::fprintf(out, "\n");
    for (const auto& format : camera.formats) {
      // '*': a format uno captures in; the others are listed for completeness.
      std::fprintf(out, "  %c %-4s  %-28s %s\n", format.converted ? '*' : ' ', format.fourcc.c_str(),
                   format.description.c_str(), format.sizes.c_str());
    }
  }
  if (!cameras.empty()) std::fprintf(out, "(* = a pixel format uno captures in)\n");
}
#else
void list_v4l2(std::FILE* out) {
  std::fprintf(out, "no V4L2 cameras: this build of uno has no V4L2 support (Linux, -DUNO_WITH_V4L2=ON)\n");
}
#endif

#ifdef UNO_HAVE_LIBCAMERA
// After the V4L2 nodes: a libcamera camera is often the same sensor seen
// through its media-controller pipeline (that is how libcamera reaches it).
void list_libcamera(std::FILE* out) {
  auto plugin = platform::libcamera_plugin();
  if (!plugin) {
    std::fprintf(out, "no libcamera cameras: %s\n", plugin.error().message.c_str());
    return;
  }
  const auto cameras = (*plugin)->list_cameras();
  if (cameras.empty()) std::fprintf(out, "no libcamera cameras found\n");
  for (const auto& camera : cameras) {
    std::fprintf(out, "%s  %s%s%s\n", camera.spec.c_str(), camera.id.c_str(), camera.note.empty() ? "" : "  ",
                 camera.note.c_str());
    for (const auto& format : camera.formats) {
      std::fprintf(out, "  %c %-8s  %s\n", format.converted ? '*' : ' ', format.name.c_str(), format.sizes.c_str());
    }
  }
  if (!cameras.empty()) std::fprintf(out, "(* = a pixel format uno captures in)\n");
}
#else
void list_libcamera(std::FILE* out) {
  std::fprintf(out, "no libcamera cameras: this build of uno has no libcamera support (-DUNO_WITH_LIBCAMERA=ON)\n");
}
#endif

void list_cameras(std::FILE* out) {
  list_v4l2(out);
  list_libcamera(out);
}

}  // namespace

int cameras_command(int argc, const char* const* /*argv*/, std::FILE* out, std::FILE* err) {
  if (argc > 1) {
    std::fprintf(err, "uno cameras: takes no arguments\n");
    return 2;
  }
  list_cameras(out);
  return 0;
}

}  // namespace uno::cli
