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

// The exponentials, the logarithm and the angle are defined in
// src/core/se3.cpp: they use uno's own sin and atan2 (the same bits on every
// platform), which are not part of the installed API.

// Rodrigues' formula with a Taylor expansion near zero (no division by a tiny angle).
Mat3 so3_exp(const Vec3& phi);

// Inverse of so3_exp for a proper rotation; the angle is in [0, pi].
Vec3 so3_log(const Mat3& R);

class SE3 {
 public:
  SE3() : R_(Mat3::Identity()), t_(Vec3::Zero()) {}
  SE3(const Mat3& R, const Vec3& t) : R_(R), t_(t) {}
  SE3(const Quat& q, const Vec3& t) : R_(q.normalized().toRotationMatrix()), t_(t) {}

  static SE3 identity() { return SE3(); }

  // exp of xi = (rho, phi): the rotation part is so3_exp(phi), the
  // translation V(phi) * rho (closed form of the SE(3) exponential).
  static SE3 exp(const Vec6& xi);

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
double rotation_angle_rad(const Mat3& R);

}  // namespace uno
