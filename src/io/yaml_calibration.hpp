// The YAML calibration flavours, told apart by their keys:
//   cam0: {...}                      Kalibr camchain (first camera)
//   camera_model/intrinsics at top   EuRoC sensor.yaml
//   camera_matrix                    OpenCV (calibration sample) or ROS camera_info
#pragma once

#include <string>
#include <string_view>

#include "io/parsed_calibration.hpp"
#include "io/yaml_fields.hpp"
#include "uno/result.hpp"

namespace uno::io {

Result<ParsedCalibration> parse_yaml_calibration(const std::string& path, std::string_view text);

// Kalibr's per-camera keys; EuRoC uses the same at the document root
// (with "distortion_coefficients" for Kalibr's "distortion_coeffs").
Result<ParsedCalibration> parse_kalibr_camera(const YamlFile& file, const YamlBlock& camera);

// camera_matrix (3x3), distortion_coefficients (optional; 4, 5, 8, 12 or
// 14 values, terms past k3 must be zero), image_width, image_height and an
// optional distortion_model (plumb_bob / equidistant, ROS spelling).
Result<ParsedCalibration> parse_opencv_camera(const YamlFile& file, const YamlBlock& root);

}  // namespace uno::io
