// Pinhole: the two steps every model shares. A ray is first cut by the
// image plane z = 1 (central projection), and a point of that plane is
// mapped to pixels by the intrinsic matrix K (focal lengths, principal point).
// The distorted models insert their distortion between the two.
#pragma once

#include "uno/camera/camera.hpp"

namespace uno::camera {

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
};

PinholeIntrinsics pinhole_intrinsics(const CameraIntrinsics& k);

// Image-plane point -> pixel (u = fx x + cx). d(uv)/d(xy) is diag(fx, fy).
Vec2 plane_to_pixel(const PinholeIntrinsics& k, const Vec2& xy);

// Pixel -> image-plane point, the exact inverse of plane_to_pixel.
Vec2 pixel_to_plane(const PinholeIntrinsics& k, const Vec2& uv_px);

// Left-multiplies a Jacobian with respect to the image plane by diag(fx, fy),
// turning it into one with respect to pixels.
template <int Cols>
Eigen::Matrix<double, 2, Cols> scale_to_pixels(const PinholeIntrinsics& k,
                                               const Eigen::Matrix<double, 2, Cols>& J_xy) {
  Eigen::Matrix<double, 2, Cols> J_uv = J_xy;
  J_uv.row(0) *= k.fx;
  J_uv.row(1) *= k.fy;
  return J_uv;
}

// Central projection p_cam -> (X/Z, Y/Z) with d(xy)/d(p_cam). Only defined
// in front of the camera (Z > 0); returns false otherwise.
bool central_project(const Vec3& p_cam, Vec2* xy, Mat23* J_xy_p);

}  // namespace uno::camera
