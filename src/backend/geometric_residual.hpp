// The geometric (depth-consistency) residual of one tracked landmark between
// its host h and a target keyframe t, both with a depth-prior sample at the
// landmark's pixel and an affine map D = A d^ + B (UNO.md, section 5):
//   D_h = A_h d^_h + B_h,   P_t = T_th (D_h * (x_h, y_h, 1)),
//   r = (P_t.z - D_t) / (P_t.z + D_t),   D_t = A_t d^_t + B_t,
// the shared loss library's normalised depth difference (loss/geometric_error.hpp),
// signed so that Gauss-Newton can square it. The correspondence is the
// track's (the prior is sampled at tracked pixels only), so no depth-map
// gradient enters; the unknowns are both poses and both (A, B).
// Jacobians for left perturbations T' = exp(xi) T of T_cam_world.
#pragma once

#include <Eigen/Core>

#include "loss/geometric_error.hpp"
#include "uno/se3.hpp"

namespace uno {

struct GeometricLinearization {
  double residual = 0.0;
  Eigen::Matrix<double, 1, 6> J_host;           // d r / d xi_host
  Eigen::Matrix<double, 1, 6> J_target;         // d r / d xi_target
  Eigen::Matrix<double, 1, 2> J_affine_host;    // d r / d (A_h, B_h)
  Eigen::Matrix<double, 1, 2> J_affine_target;  // d r / d (A_t, B_t)
};

struct GeometricSamples {
  Vec2 xy_host = Vec2::Zero();  // the landmark's bearing in the host
  double prior_host = 0.0;      // d^_h, the prior's units
  double prior_target = 0.0;    // d^_t
};

// False when a depth is not positive (behind a camera, or a map that makes
// the prior negative): the residual is then undefined.
inline bool geometric_residual(const SE3& T_target_host, const GeometricSamples& s, double A_h, double B_h, double A_t,
                               double B_t, double* residual) {
  const double D_h = A_h * s.prior_host + B_h;
  const double D_t = A_t * s.prior_target + B_t;
  if (!(D_h > 0.0) || !(D_t > 0.0)) return false;
  const Vec3 P = T_target_host * (D_h * Vec3(s.xy_host.x(), s.xy_host.y(), 1.0));
  if (!(P.z() > 0.0)) return false;
  *residual = loss::geometric_residual(P.z(), D_t);
  return true;
}

inline bool linearize_geometric(const SE3& T_target_host, const GeometricSamples& s, double A_h, double B_h, double A_t,
                                double B_t, GeometricLinearization* out) {
  const double D_h = A_h * s.prior_host + B_h;
  const double D_t = A_t * s.prior_target + B_t;
  if (!(D_h > 0.0) || !(D_t > 0.0)) return false;
  const Vec3 b(s.xy_host.x(), s.xy_host.y(), 1.0);
  const Vec3 X_h = D_h * b;
  const Mat3& R = T_target_host.rotation();
  const Vec3 P = R * X_h + T_target_host.translation();
  const double z = P.z();
  if (!(z > 0.0)) return false;
  out->residual = loss::geometric_residual(z, D_t);
  const double sum2 = (z + D_t) * (z + D_t);
  const double dr_dz = 2.0 * D_t / sum2;
  const double dr_dD = -2.0 * z / sum2;
  // d P / d xi_t = [I, -hat(P)], d P / d xi_h = [-R, R hat(X_h)]: their z rows.
  const Eigen::Matrix<double, 1, 3> Rz = R.row(2);
  out->J_target << 0.0, 0.0, 1.0, P.y(), -P.x(), 0.0;
  out->J_target *= dr_dz;
  out->J_host.leftCols<3>() = -dr_dz * Rz;
  out->J_host.rightCols<3>() = dr_dz * Rz * hat(X_h);
  const double dz_dD_h = Rz.dot(b);
  out->J_affine_host << dr_dz * dz_dD_h * s.prior_host, dr_dz * dz_dD_h;
  out->J_affine_target << dr_dD * s.prior_target, dr_dD;
  return true;
}

}  // namespace uno
