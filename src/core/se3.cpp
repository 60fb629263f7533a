#include "uno/se3.hpp"

#include "core/det_math.hpp"

namespace uno {

Mat3 so3_exp(const Vec3& phi) {
  const double theta2 = phi.squaredNorm();
  const Mat3 K = hat(phi);
  double a, b;
  if (theta2 < 1e-12) {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else {
    const double theta = std::sqrt(theta2);
    double sin_theta, cos_theta;
    det_sincos(theta, &sin_theta, &cos_theta);
    a = sin_theta / theta;
    b = (1.0 - cos_theta) / theta2;
  }
  return Mat3::Identity() + a * K + b * K * K;
}

// Through the unit quaternion (w, v) = (cos(theta/2), sin(theta/2) axis),
// which Eigen takes from R with sqrt alone: theta = 2 atan2(|v|, |w|),
// with det_atan2 rather than Eigen::AngleAxis' libm calls (same bits on
// every platform), and phi = theta / sin(theta/2) * v, by its series near 0.
Vec3 so3_log(const Mat3& R) {
  const Quat q = Quat(R).normalized();
  const Vec3 v = q.w() < 0.0 ? Vec3(-q.vec()) : Vec3(q.vec());  // w >= 0: theta in [0, pi]
  const double w = std::abs(q.w());
  const double sin_half = v.norm();
  constexpr double kSeriesBelowSinHalf = 1e-8;               // theta / sin(theta/2) = 2 + theta^2 / 12 + ...
  if (sin_half < kSeriesBelowSinHalf) return (2.0 / w) * v;  // 2 atan(s/w)/s = (2/w)(1 - s^2/(3w^2)): s^2 < 1e-16
  return (2.0 * det_atan2(sin_half, w) / sin_half) * v;
}

SE3 SE3::exp(const Vec6& xi) {
  const Vec3 rho = xi.head<3>();
  const Vec3 phi = xi.tail<3>();
  const double theta2 = phi.squaredNorm();
  const Mat3 K = hat(phi);
  double b, c;
  if (theta2 < 1e-12) {
    b = 0.5 - theta2 / 24.0;
    c = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    const double theta = std::sqrt(theta2);
    // (1 - cos) / theta^2 by the half-angle identity: 1 - cos(theta)
    // cancels to a 1e-4 relative error near theta = 1e-6, and b scales
    // the first-order term of V (the translation would be 1e-10 off).
    const double sinc_half = det_sin(0.5 * theta) / (0.5 * theta);
    b = 0.5 * sinc_half * sinc_half;
    c = (theta - det_sin(theta)) / (theta2 * theta);
  }
  const Mat3 V = Mat3::Identity() + b * K + c * K * K;
  return SE3(so3_exp(phi), V * rho);
}

// atan2 of the sine (from the skew part) and the cosine (from the trace):
// acos of the cosine alone loses half the digits near 0 (1e-8 rad reads
// as 0, 1e-7 rad is 1% off).
double rotation_angle_rad(const Mat3& R) {
  const Vec3 two_sin_axis(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return det_atan2(0.5 * two_sin_axis.norm(), 0.5 * (R.trace() - 1.0));
}

}  // namespace uno
