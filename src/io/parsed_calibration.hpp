// What a calibration-format parser hands back before the camera is built:
// the intrinsics plus where in the file they came from, so that the
// checks made afterwards (size hint, Camera::create) can point at a line.
#pragma once

#include "uno/camera/camera.hpp"

namespace uno::io {

struct ParsedCalibration {
  CameraIntrinsics intrinsics;  // width == height == 0: the format carries no size
  int intrinsics_line = 0;      // 0: not known
  int size_line = 0;            // 0: not known
};

// Pinhole when every coefficient is zero: files write zeros for "none".
inline CameraModelType radtan_or_pinhole(const CameraIntrinsics& k) {
  for (double c : k.dist) {
    if (c != 0.0) return CameraModelType::kRadTan;
  }
  return CameraModelType::kPinhole;
}

}  // namespace uno::io
