// The camera model a V4L2 source runs with until --calib gives the real
// one: an ideal pinhole with fx = fy = width (about 53 degrees horizontal
// field of view, typical of webcams and onboard modules) and the principal
// point at the image centre. Wrong intrinsics distort the trajectory's
// shape but still show whether the camera and the tracking work, which is
// what a first `uno run /dev/video0` is for; the CLI warns (platform/v4l2/README.md).
#pragma once

#include <string>

#include "uno/camera/camera.hpp"
#include "uno/result.hpp"

namespace uno::platform {

Result<Camera> default_camera_guess(int width, int height);
std::string default_camera_warning(const std::string& device);

}  // namespace uno::platform
