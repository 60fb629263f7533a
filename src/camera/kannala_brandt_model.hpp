// Kannala-Brandt equidistant fisheye, as in OpenCV fisheye and Kalibr
// 'equidistant'. A ray at angle theta from the optical axis lands at radius
//   theta_d = theta (1 + k1 theta^2 + k2 theta^4 + k3 theta^6 + k4 theta^8)
// on the distorted image plane, along the ray's azimuth. Working with theta
// instead of the undistorted radius tan(theta) lets rays at and beyond 90
// degrees (Z <= 0) be imaged, which wide fisheye lenses do.
#pragma once

#include <array>

#include "uno/camera/camera.hpp"

namespace uno::camera {

constexpr int kKannalaBrandtCoeffCount = 4;
// Order of the coefficients in CameraIntrinsics::dist.
constexpr std::array<const char*, kKannalaBrandtCoeffCount> kKannalaBrandtCoeffNames = {"k1", "k2", "k3",
                                                                                       "k4"};

struct KannalaBrandtCoeffs {
  double k1 = 0, k2 = 0, k3 = 0, k4 = 0;
};

KannalaBrandtCoeffs kannala_brandt_coeffs(const CameraIntrinsics& k);

// theta_d(theta) and, optionally, d theta_d / d theta.
double kb_theta_d(const KannalaBrandtCoeffs& c, double theta_rad, double* dthetad_dtheta);

// Largest ray angle (at most pi) up to which theta_d keeps growing, i.e.
// where the model is invertible.
double kb_max_theta(const KannalaBrandtCoeffs& c);

// Ray in the camera frame -> distorted image-plane point, with
// d(xy_d)/d(p_cam). Any ray with theta < max_theta_rad, Z <= 0 included.
bool kb_distort_ray(const KannalaBrandtCoeffs& c, double max_theta_rad, const Vec3& p_cam, Vec2* xy_d,
                    Mat23* J_xyd_p);

// Inverts theta_d(theta) on [0, max_theta_rad) by Newton's method
// safeguarded with bisection (theta_d is monotonic there, so it converges).
bool kb_solve_theta(const KannalaBrandtCoeffs& c, double max_theta_rad, double theta_d, double* theta_rad);

// Distorted image-plane point -> unit bearing in the camera frame.
bool kb_unproject_plane(const KannalaBrandtCoeffs& c, double max_theta_rad, const Vec2& xy_d, Vec3* bearing);

}  // namespace uno::camera
