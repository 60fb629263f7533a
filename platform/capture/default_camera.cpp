#include "capture/default_camera.hpp"

namespace uno::platform {

Result<Camera> default_camera_guess(int width, int height) {
  CameraIntrinsics k;
  k.type = CameraModelType::kPinhole;
  k.fx = width;
  k.fy = width;  // square pixels
  k.cx = 0.5 * width;
  k.cy = 0.5 * height;
  k.width = width;
  k.height = height;
  return Camera::create(k);
}

std::string default_camera_warning(const std::string& device) {
  return "no --calib for " + device +
         ": assuming an undistorted pinhole camera with fx = fy = image width (53 deg horizontal field of view) and "
         "the principal point at the centre; the trajectory's shape is only as good as that guess (calibrate the camera "
         "and pass --calib FILE)";
}

}  // namespace uno::platform
