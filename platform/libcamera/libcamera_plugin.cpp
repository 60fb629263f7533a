#include "libcamera/libcamera_plugin.hpp"

namespace uno::platform {
namespace {

Result<std::unique_ptr<FrameSource>> open_source(const LibcameraRequest& request) {
  auto source = LibcameraSource::open(request);
  if (!source) return source.error();
  return std::unique_ptr<FrameSource>(std::move(*source));
}

const LibcameraFormat& source_format(const FrameSource& source) {
  return static_cast<const LibcameraSource&>(source).format();
}

Status use_source_calibration(FrameSource& source, const Camera& camera) {
  return static_cast<LibcameraSource&>(source).use_calibration(camera);
}

constexpr LibcameraPlugin kPlugin{kLibcameraPluginAbi, open_source, source_format, use_source_calibration,
                                  list_libcamera_cameras};

}  // namespace
}  // namespace uno::platform

extern "C" const uno::platform::LibcameraPlugin* uno_libcamera_plugin() { return &uno::platform::kPlugin; }
