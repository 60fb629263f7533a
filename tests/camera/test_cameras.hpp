// Calibrations the camera tests run on: real ones where they exist
// (EuRoC cam0, TUM-VI cam0) and made-up ones that exercise folds.
#pragma once

#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "uno/camera/camera.hpp"

namespace uno::test {

struct NamedIntrinsics {
  std::string name;
  CameraIntrinsics intrinsics;
};

inline CameraIntrinsics euroc_cam0_radtan() {
  return {.type = CameraModelType::kRadTan,
          .fx = 458.654,
          .fy = 457.296,
          .cx = 367.215,
          .cy = 248.375,
          .dist = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0.0},
          .width = 752,
          .height = 480};
}

inline CameraIntrinsics euroc_cam0_pinhole() {
  CameraIntrinsics k = euroc_cam0_radtan();
  k.type = CameraModelType::kPinhole;
  k.dist = {};
  return k;
}

// A wide automotive lens with all five coefficients set; its radial profile
// folds at r = 1.63 (distorted radius 1.08), beyond the image corners (0.92).
inline CameraIntrinsics wide_radtan_k3() {
  return {.type = CameraModelType::kRadTan,
          .fx = 718.856,
          .fy = 718.856,
          .cx = 607.193,
          .cy = 185.216,
          .dist = {-0.34, 0.16, 0.0012, -0.0004, -0.03},
          .width = 1241,
          .height = 376};
}

// TUM-VI cam0 (equidistant, 195 degree lens): image corners see rays at
// ~113 degrees from the optical axis.
inline CameraIntrinsics tumvi_cam0_kb() {
  return {.type = CameraModelType::kKannalaBrandt,
          .fx = 190.97847715128717,
          .fy = 190.9733070521226,
          .cx = 254.93170605935475,
          .cy = 256.8974428996504,
          .dist = {0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202, 0.00020293673591811182, 0.0},
          .width = 512,
          .height = 512};
}

// Test names print the calibration's name, not its bytes.
inline void PrintTo(const NamedIntrinsics& named, std::ostream* os) { *os << named.name; }

inline std::vector<NamedIntrinsics> all_test_intrinsics() {
  return {{"pinhole_euroc", euroc_cam0_pinhole()},
          {"radtan_euroc", euroc_cam0_radtan()},
          {"radtan_wide_k3", wide_radtan_k3()},
          {"kb_tumvi", tumvi_cam0_kb()}};
}

inline Camera make_camera(const CameraIntrinsics& k) {
  auto camera = Camera::create(k);
  EXPECT_TRUE(camera.ok()) << camera.error().message;
  return std::move(camera).value();
}

// Pixels on a regular grid over the whole image, the last row and column
// included.
inline std::vector<Vec2> pixel_grid(const Camera& camera, int step_px) {
  std::vector<Vec2> pixels;
  auto axis = [step_px](int size) {
    std::vector<double> values;
    for (int v = 0; v < size - 1; v += step_px) values.push_back(v);
    values.push_back(size - 1);
    return values;
  };
  for (double v : axis(camera.height())) {
    for (double u : axis(camera.width())) pixels.emplace_back(u, v);
  }
  return pixels;
}

}  // namespace uno::test
