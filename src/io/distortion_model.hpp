// Distortion model names as calibration tools spell them, mapped onto
// uno's camera models, and the coefficient counts each accepts.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "uno/camera/camera.hpp"

namespace uno::io {

enum class DistortionFamily {
  kNone,         // "none"
  kRadTan,       // "radtan" (Kalibr), "radial-tangential" (EuRoC), "plumb_bob" /
                 // "rational_polynomial" (ROS; extra terms must be zero)
  kEquidistant,  // "equidistant" (Kalibr, ROS), "equi", "fisheye", "kannala_brandt"
};

std::optional<DistortionFamily> distortion_family_from_name(std::string_view name);

// Sets k->type and k->dist. RadTan takes k1 k2 p1 p2 [k3] and OpenCV's
// longer vectors (8, 12, 14 values) when every term past k3 is zero;
// equidistant takes exactly k1..k4; none takes nothing or zeros. All-zero
// radtan is a pinhole. On failure `problem` says what is wrong.
bool assign_distortion(DistortionFamily family, const std::vector<double>& coeffs, CameraIntrinsics* k,
                       std::string* problem);

}  // namespace uno::io
