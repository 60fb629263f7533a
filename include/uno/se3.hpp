// SE3: a rigid transform T_a_b that maps points from frame b into frame a,
//   p_a = T_a_b * p_b = R_a_b * p_b + t_a_b.
//
// Naming convention used throughout uno: T_world_cam is the camera-to-world
// pose (the camera's position in the world is T_world_cam.translation()).
// Composition reads left to right over matching inner frames:
//   T_world_cam1 = T_world_cam0 * T_cam0_cam1.
//
// Perturbations are on the left in the tangent space:
//   T' = exp(xi) * T, xi = (rho, phi) with rho translational, phi rotational.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "uno/det_math.hpp"

namespace uno {

using Vec2 = Eigen::Vector2d;
using Vec3 = Eigen::Vector3d;
using Vec6 = Eigen::Matrix<double, 6, 1>;
using Mat3 = Eigen::Matrix3d;
using Mat4 = Eigen::Matrix4d;
using Quat = Eigen::Quaterniond;

// Skew-symmetric matrix: hat(a) * b == a.cross(b).
inline Mat3 hat(const Vec3& a) {
  Mat3 m;
  m << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  return m;
}

// Rodrigues' formula with a Taylor expansion near zero (no division by a tiny angle).
inline Mat3 so3_exp(const Vec3& phi) {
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

// Inverse of so3_exp for a proper rotation; the angle is in [0, pi].
// Through the unit quaternion (w, v) = (cos(theta/2), sin(theta/2) axis),
// which Eigen takes from R with sqrt alone: theta = 2 atan2(|v|, |w|),
// with det_atan2 rather than Eigen::AngleAxis' libm calls (same bits on
// every platform), and phi = theta / sin(theta/2) * v, by its series near 0.
inline Vec3 so3_log(const Mat3& R) {
  const Quat q = Quat(R).normalized();
  const Vec3 v = q.w() < 0.0 ? Vec3(-q.vec()) : Vec3(q.vec());  // w >= 0: theta in [0, pi]
  const double w = std::abs(q.w());
  const double sin_half = v.norm();
  constexpr double kSeriesBelowSinHalf = 1e-8;  // theta / sin(theta/2) = 2 + theta^2 / 12 + ...
  if (sin_half < kSeriesBelowSinHalf) return (2.0 / w) * v;  // 2 atan(s/w)/s = (2/w)(1 - s^2/(3w^2)): s^2 < 1e-16
  return (2.0 * det_atan2(sin_half, w) / sin_half) * v;
}

class SE3 {
 public:
  SE3() : R_(Mat3::Identity()), t_(Vec3::Zero()) {}
  SE3(const Mat3& R, const Vec3& t) : R_(R), t_(t) {}
  SE3(const Quat& q, const Vec3& t) : R_(q.normalized().toRotationMatrix()), t_(t) {}

  static SE3 identity() { return SE3(); }

  // exp of xi = (rho, phi): the rotation part is so3_exp(phi), the
  // translation V(phi) * rho (closed form of the SE(3) exponential).
  static SE3 exp(const Vec6& xi) {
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

  const Mat3& rotation() const { return R_; }
  const Vec3& translation() const { return t_; }
  Mat3& rotation() { return R_; }
  Vec3& translation() { return t_; }
  Quat quaternion() const { return Quat(R_).normalized(); }

  Mat4 matrix() const {
    Mat4 m = Mat4::Identity();
    m.topLeftCorner<3, 3>() = R_;
    m.topRightCorner<3, 1>() = t_;
    return m;
  }

  SE3 inverse() const {
    const Mat3 Rt = R_.transpose();
    return SE3(Rt, -(Rt * t_));
  }

  SE3 operator*(const SE3& other) const { return SE3(R_ * other.R_, R_ * other.t_ + t_); }
  Vec3 operator*(const Vec3& p) const { return R_ * p + t_; }

  // Re-orthonormalise after long chains of compositions.
  void normalize() { R_ = Quat(R_).normalized().toRotationMatrix(); }

 private:
  Mat3 R_;
  Vec3 t_;
};

// Angle of a rotation (e.g. of the relative rotation R_a^T R_b), in [0, pi].
// atan2 of the sine (from the skew part) and the cosine (from the trace):
// acos of the cosine alone loses half the digits near 0 (1e-8 rad reads
// as 0, 1e-7 rad is 1% off).
inline double rotation_angle_rad(const Mat3& R) {
  const Vec3 two_sin_axis(R(2, 1) - R(1, 2), R(0, 2) - R(2, 0), R(1, 0) - R(0, 1));
  return det_atan2(0.5 * two_sin_axis.norm(), 0.5 * (R.trace() - 1.0));
}

}  // namespace uno
