// The libcamera adapter as a loadable module (uno_libcamera.so), so that a
// run that opens no libcamera camera does not map libcamera and what it
// pulls in (gnutls, lttng-ust, udev, libyaml, ...: ~6 MB of resident pages
// in every process that links it). libcamera_loader.hpp opens the module
// on first use; the module's one exported C function hands back this table.
//
// The module is built with the executable, from the same tree, and leaves
// uno's own symbols (Camera, the grey conversions, the stop signals, Error)
// to the executable that loads it (linked with its symbols exported): one
// copy of uno in the process, and no PIC build of the library for it. So
// the table's C++ types cross the boundary unchanged; kLibcameraPluginAbi
// catches a module left over from another version of this table.
#pragma once

#include <memory>
#include <vector>

#include "libcamera/libcamera_camera_list.hpp"
#include "libcamera/libcamera_source.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/result.hpp"

namespace uno::platform {

// Raised whenever a member of LibcameraPlugin changes.
constexpr int kLibcameraPluginAbi = 1;
// What the module exports (extern "C": looked up by this name).
constexpr const char* kLibcameraPluginEntry = "uno_libcamera_plugin";

struct LibcameraPlugin {
  int abi = kLibcameraPluginAbi;
  // LibcameraSource::open. The source's code lives in the module, which is
  // therefore never unloaded (libcamera_loader.cpp).
  Result<std::unique_ptr<FrameSource>> (*open)(const LibcameraRequest& request) = nullptr;
  // LibcameraSource::format and ::use_calibration of a source open() made
  // (any other FrameSource is undefined behaviour).
  const LibcameraFormat& (*format)(const FrameSource& source) = nullptr;
  Status (*use_calibration)(FrameSource& source, const Camera& camera) = nullptr;
  // list_libcamera_cameras (`uno cameras`).
  std::vector<LibcameraListedCamera> (*list_cameras)() = nullptr;
};

}  // namespace uno::platform

// The module's entry point: the table, valid for the life of the process.
extern "C" const uno::platform::LibcameraPlugin* uno_libcamera_plugin();
