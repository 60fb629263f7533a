// SE(3) tangent-space tools the pose-graph residual needs and include/uno/se3.hpp
// does not carry: log, adjoint and the inverse left Jacobian, all in uno's
// (rho, phi) ordering and for left perturbations T' = exp(xi) * T.
#pragma once

#include <cmath>

#include <Eigen/Core>

#include "core/det_math.hpp"
#include "uno/se3.hpp"

namespace uno {

using Mat6 = Eigen::Matrix<double, 6, 6>;

// Below this squared angle the closed forms divide by ~0: use their series.
constexpr double kSmallAngleSq_rad2 = 1e-10;

// Inverse of the SO(3) left Jacobian:
//   J^-1 = I - phi^/2 + (1/theta^2 - (1 + cos) / (2 theta sin)) phi^ phi^.
inline Mat3 so3_left_jacobian_inverse(const Vec3& phi) {
  const double theta2 = phi.squaredNorm();
  const Mat3 K = hat(phi);
  double c;
  if (theta2 < kSmallAngleSq_rad2) {
    c = 1.0 / 12.0 + theta2 / 720.0;
  } else {
    const double theta = std::sqrt(theta2);
    double s, cos_theta;
    det_sincos(theta, &s, &cos_theta);
    c = 1.0 / theta2 - (1.0 + cos_theta) / (2.0 * theta * s);
  }
  return Mat3::Identity() - 0.5 * K + c * K * K;
}

// log of SE(3): xi = (rho, phi) with exp(xi) == T; rho = V(phi)^-1 t.
inline Vec6 se3_log(const SE3& T) {
  const Vec3 phi = so3_log(T.rotation());
  Vec6 xi;
  xi.head<3>() = so3_left_jacobian_inverse(phi) * T.translation();  // V == J_l(SO3)
  xi.tail<3>() = phi;
  return xi;
}

// Adj(T) with exp(Adj(T) xi) = T exp(xi) T^-1; for (rho, phi): [[R, t^ R], [0, R]].
inline Mat6 se3_adjoint(const SE3& T) {
  Mat6 A;
  const Mat3& R = T.rotation();
  A.topLeftCorner<3, 3>() = R;
  A.topRightCorner<3, 3>() = hat(T.translation()) * R;
  A.bottomLeftCorner<3, 3>().setZero();
  A.bottomRightCorner<3, 3>() = R;
  return A;
}

// The coupling block Q(rho, phi) of the SE(3) left Jacobian (Barfoot, "State
// Estimation for Robotics", eq. 7.86), with series for small angles.
inline Mat3 se3_left_jacobian_q(const Vec3& rho, const Vec3& phi) {
  const Mat3 P = hat(phi);
  const Mat3 Rh = hat(rho);
  const double theta2 = phi.squaredNorm();
  double c1, c2, c3;
  if (theta2 < kSmallAngleSq_rad2) {
    c1 = 1.0 / 6.0 - theta2 / 120.0;
    c2 = 1.0 / 24.0 - theta2 / 720.0;
    c3 = 1.0 / 120.0 - theta2 / 2520.0;
  } else {
    const double theta = std::sqrt(theta2);
    double s, c;
    det_sincos(theta, &s, &c);
    c1 = (theta - s) / (theta2 * theta);
    c2 = (theta2 + 2.0 * c - 2.0) / (2.0 * theta2 * theta2);
    c3 = (2.0 * theta - 3.0 * s + theta * c) / (2.0 * theta2 * theta2 * theta);
  }
  const Mat3 PR = P * Rh;
  const Mat3 RP = Rh * P;
  const Mat3 PRP = PR * P;
  return 0.5 * Rh + c1 * (PR + RP + PRP) + c2 * (P * PR + RP * P - 3.0 * PRP) + c3 * (PRP * P + P * PRP);
}

// Inverse SE(3) left Jacobian, by its block-triangular structure:
//   J = [[Js, Q], [0, Js]]  ->  J^-1 = [[Js^-1, -Js^-1 Q Js^-1], [0, Js^-1]].
// d log(exp(delta) T) / d delta at delta = 0 is exactly this at xi = log(T).
inline Mat6 se3_left_jacobian_inverse(const Vec6& xi) {
  const Mat3 Js_inv = so3_left_jacobian_inverse(xi.tail<3>());
  const Mat3 Q = se3_left_jacobian_q(xi.head<3>(), xi.tail<3>());
  Mat6 J;
  J.topLeftCorner<3, 3>() = Js_inv;
  J.topRightCorner<3, 3>() = -Js_inv * Q * Js_inv;
  J.bottomLeftCorner<3, 3>().setZero();
  J.bottomRightCorner<3, 3>() = Js_inv;
  return J;
}

}  // namespace uno
