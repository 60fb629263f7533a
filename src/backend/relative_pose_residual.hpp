// Pose-graph residual between two keyframes: a measured relative pose
// T_j_i (maps points of camera i into camera j, e.g. a decoder expert's
// estimate) against the current T_cam_world of both,
//   r = log(T_j * T_i^-1 * T_j_i_measured^-1)    (rho, phi), zero when consistent.
// With left perturbations T_j' = exp(a) T_j and T_i' = exp(b) T_i the error
// becomes exp(a) exp(-Adj(T_j T_i^-1) b) E, so with J = J_l^-1(r):
//   d r / d a = J,   d r / d b = -J Adj(T_j T_i^-1).
#pragma once

#include "backend/se3_tangent.hpp"
#include "uno/se3.hpp"

namespace uno {

struct RelativePoseLinearization {
  Vec6 residual;
  Mat6 J_i;  // d r / d xi_i
  Mat6 J_j;  // d r / d xi_j
};

inline Vec6 relative_pose_residual(const SE3& T_i_world, const SE3& T_j_world, const SE3& T_j_i_measured) {
  return se3_log(T_j_world * T_i_world.inverse() * T_j_i_measured.inverse());
}

inline RelativePoseLinearization linearize_relative_pose(const SE3& T_i_world, const SE3& T_j_world,
                                                         const SE3& T_j_i_measured) {
  const SE3 T_j_i = T_j_world * T_i_world.inverse();
  RelativePoseLinearization lin;
  lin.residual = se3_log(T_j_i * T_j_i_measured.inverse());
  lin.J_j = se3_left_jacobian_inverse(lin.residual);
  lin.J_i = -lin.J_j * se3_adjoint(T_j_i);
  return lin;
}

}  // namespace uno
