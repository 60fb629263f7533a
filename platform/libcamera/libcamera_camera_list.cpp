#include "libcamera/libcamera_camera_list.hpp"

#include <libcamera/stream.h>

#include "libcamera/camera_manager.hpp"
#include "libcamera/libcamera_source.hpp"
#include "libcamera/luma_format.hpp"

namespace uno::platform {
namespace {

namespace lc = libcamera;

std::string sizes_of(const lc::StreamFormats& formats, const lc::PixelFormat& format) {
  std::string text;
  for (const lc::Size& size : formats.sizes(format)) text += (text.empty() ? "" : " ") + size.toString();
  if (!text.empty()) return text;
  const lc::SizeRange range = formats.range(format);
  return range.min.toString() + "-" + range.max.toString();
}

LibcameraListedCamera list_one(lc::Camera& camera, std::size_t index) {
  LibcameraListedCamera listed;
  listed.spec = kLibcameraPrefix + std::to_string(index);
  listed.id = camera.id();
  // Listing needs no acquire: a camera another program streams from is listed too.
  auto config = camera.generateConfiguration({lc::StreamRole::Viewfinder});
  if (!config || config->empty()) {
    listed.note = "no viewfinder stream";
    return listed;
  }
  const lc::StreamFormats& formats = config->at(0).formats();
  for (const lc::PixelFormat& format : formats.pixelformats()) {
    const std::string name = format.toString();
    listed.formats.push_back({name, sizes_of(formats, format), luma_format(name).has_value()});
  }
  return listed;
}

}  // namespace

std::vector<LibcameraListedCamera> list_libcamera_cameras() {
  std::vector<LibcameraListedCamera> listed;
  auto manager = shared_camera_manager();
  if (!manager) {
    listed.push_back({"libcamera", "", {}, manager.error().message});
    return listed;
  }
  const auto cameras = (*manager)->cameras();
  for (std::size_t i = 0; i < cameras.size(); ++i) listed.push_back(list_one(*cameras[i], i));
  return listed;
}

}  // namespace uno::platform
