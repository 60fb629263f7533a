// Radial-tangential ("plumb bob") distortion, as in OpenCV and Kalibr
// 'radtan'. On the undistorted image plane, with r2 = x^2 + y^2:
//   x_d = x (1 + k1 r2 + k2 r2^2 + k3 r2^3) + 2 p1 x y + p2 (r2 + 2 x^2)
//   y_d = y (1 + k1 r2 + k2 r2^2 + k3 r2^3) + p1 (r2 + 2 y^2) + 2 p2 x y
// The polynomial is only a model of the lens inside the calibrated field of
// view: far out it folds back (several rays on one pixel), so the model
// is restricted to the radius where its radial profile stops growing.
#pragma once

#include <array>

#include "uno/camera/camera.hpp"

namespace uno::camera {

constexpr int kRadTanCoeffCount = 5;
// Order of the coefficients in CameraIntrinsics::dist.
constexpr std::array<const char*, kRadTanCoeffCount> kRadTanCoeffNames = {"k1", "k2", "p1", "p2", "k3"};

struct RadTanCoeffs {
  double k1 = 0, k2 = 0, p1 = 0, p2 = 0, k3 = 0;
};

RadTanCoeffs radtan_coeffs(const CameraIntrinsics& k);

// Undistorted -> distorted image-plane point, with d(xy_d)/d(xy).
Vec2 radtan_distort(const RadTanCoeffs& c, const Vec2& xy, Mat22* J_xyd_xy);

// Undistorted radius at which d r_d / d r of the radial part first reaches
// zero; +infinity when it does not within any plausible field of view.
double radtan_max_radius(const RadTanCoeffs& c);

// True inside the invertible domain: below the fold radius and with a
// Jacobian that preserves orientation (tangential terms can fold it too).
bool radtan_in_domain(double max_radius, const Vec2& xy, const Mat22& J_xyd_xy);

// Distorted -> undistorted image-plane point by damped Gauss-Newton on
// radtan_distort. False when no point of the domain distorts onto xy_d
// to within the tolerance.
bool radtan_undistort(const RadTanCoeffs& c, double max_radius, const Vec2& xy_d, Vec2* xy);

}  // namespace uno::camera
