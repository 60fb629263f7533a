#include "dataset/tum_intrinsics.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>

namespace uno::dataset {
namespace {

constexpr int kTumWidth = 640;
constexpr int kTumHeight = 480;

struct TumCamera {
  std::string_view long_name;
  std::string_view short_name;
  CameraIntrinsics intrinsics;
};

// The colour camera's values from the TUM RGB-D benchmark's file-format
// page; the fr3 images were published already undistorted.
constexpr std::array<TumCamera, 3> kTumCameras = {{
    {"freiburg1", "fr1",
     {CameraModelType::kRadTan, 517.3, 516.5, 318.6, 255.3, {0.2624, -0.9531, -0.0054, 0.0026, 1.1633},
      kTumWidth, kTumHeight}},
    {"freiburg2", "fr2",
     {CameraModelType::kRadTan, 520.9, 521.0, 325.1, 249.7, {0.2312, -0.7849, -0.0033, -0.0001, 0.9172},
      kTumWidth, kTumHeight}},
    {"freiburg3", "fr3",
     {CameraModelType::kPinhole, 535.4, 539.2, 320.1, 247.6, {}, kTumWidth, kTumHeight}},
}};

std::string lower(std::string_view text) {
  std::string out(text);
  std::transform(out.begin(), out.end(), out.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return out;
}

}  // namespace

std::optional<CameraIntrinsics> tum_intrinsics_for_folder(std::string_view folder_name) {
  const std::string name = lower(folder_name);
  for (const TumCamera& camera : kTumCameras) {
    if (name.find(camera.long_name) != std::string::npos) return camera.intrinsics;
  }
  for (const TumCamera& camera : kTumCameras) {
    if (name.find(camera.short_name) != std::string::npos) return camera.intrinsics;
  }
  return std::nullopt;
}

}  // namespace uno::dataset
