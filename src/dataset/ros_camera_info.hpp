// sensor_msgs/CameraInfo, as serialised in a ROS 1 bag, to uno's camera
// intrinsics: a bag's calibration when `uno run FILE.bag` has no --calib.
// The image size, K (fx, fy, cx, cy; no skew) and D with its
// distortion_model ("plumb_bob", "rational_polynomial" with its extra
// terms zero, "equidistant"; an empty model and D: no distortion), for
// the unrectified image_raw; R and P (rectification) are not used.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "uno/camera/camera.hpp"
#include "uno/result.hpp"

namespace uno::dataset {

inline constexpr std::string_view kRosCameraInfoType = "sensor_msgs/CameraInfo";

// Errors (kInput) start with `where` (the bag and the topic).
Result<CameraIntrinsics> decode_ros_camera_info(std::span<const std::uint8_t> message, const std::string& where);

}  // namespace uno::dataset
