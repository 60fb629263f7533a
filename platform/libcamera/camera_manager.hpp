// The process's libcamera CameraManager, started once and shared: libcamera
// allows one per process (a second is a fatal error, an abort), and a
// process may list cameras, open one and try a second (the busy case).
// Internal to platform/libcamera: it names libcamera's headers.
#pragma once

#include <libcamera/camera.h>
#include <libcamera/camera_manager.h>

#include <memory>
#include <string>
#include <vector>

#include "uno/result.hpp"

namespace uno::platform {

// Started (cameras enumerated) on first use, stopped when the last user lets
// go. libcamera's log is cut to errors unless LIBCAMERA_LOG_LEVELS says
// otherwise: its warnings (e.g. an unsigned IPA run isolated) are noise in
// `uno run`'s output.
Result<std::shared_ptr<libcamera::CameraManager>> shared_camera_manager();

// The camera a spec names ("0": the first by libcamera's order, else an id);
// an input error listing the cameras present when there is none such, or a
// runtime error (busy) when another program has a media device locked (its
// camera is then not listed; camera_manager.cpp says why).
Result<std::shared_ptr<libcamera::Camera>> find_camera(libcamera::CameraManager& manager, const std::string& spec);

}  // namespace uno::platform
