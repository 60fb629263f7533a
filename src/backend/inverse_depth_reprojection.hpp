// Reprojection residual of an inverse-depth landmark anchored in its host
// keyframe, with analytic Jacobians w.r.t. both poses and the inverse depth.
//
// The landmark is p_host = (x, y, 1) / inv_depth with (x, y) its fixed
// normalised bearing in the host. Its image in the target keyframe is
//   r = pi(q) - xy_obs,   q = R_target_host * (x, y, 1) + inv_depth * t_target_host,
// q being inv_depth * p_target: the projection does not see the scale, and
// this homogeneous form stays finite for points at infinity (inv_depth -> 0).
//
// Poses are T_cam_world with the left perturbation T' = exp(xi) * T:
//   target: T_target_host' = exp(xi_t) T_target_host -> dq/dxi_t = [inv_depth I, -q^]
//   host:   T_target_host' = T_target_host exp(-xi_h) -> dq/dxi_h = [-inv_depth R, R b^]
// with b = (x, y, 1) and R = R_target_host.
#pragma once

#include "pose/reprojection_jacobian.hpp"
#include "uno/se3.hpp"

namespace uno {

struct InverseDepthLinearization {
  Vec2 residual;
  Mat26 J_host;      // d r / d xi_host
  Mat26 J_target;    // d r / d xi_target
  Vec2 J_inv_depth;  // d r / d inv_depth
};

// q (see above); q.z() > 0 and inv_depth >= 0 mean "in front of both cameras".
inline Vec3 inverse_depth_point_in_target(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m) {
  return T_target_host.rotation() * Vec3(xy_host.x(), xy_host.y(), 1.0) + inv_depth_per_m * T_target_host.translation();
}

inline bool inverse_depth_residual(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m,
                                   const Vec2& xy_obs, Vec2* residual) {
  const Vec3 q = inverse_depth_point_in_target(T_target_host, xy_host, inv_depth_per_m);
  if (!is_projectable(q)) return false;
  *residual = project_normalized(q) - xy_obs;
  return true;
}

// False (out untouched) when the point is not in front of the target camera.
inline bool linearize_inverse_depth(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m,
                                    const Vec2& xy_obs, InverseDepthLinearization* out) {
  const Mat3& R = T_target_host.rotation();
  const Vec3 b(xy_host.x(), xy_host.y(), 1.0);
  const Vec3 q = R * b + inv_depth_per_m * T_target_host.translation();
  if (!is_projectable(q)) return false;
  const Mat23 J_pi = projection_jacobian(q);
  out->residual = project_normalized(q) - xy_obs;
  out->J_target.leftCols<3>() = inv_depth_per_m * J_pi;
  out->J_target.rightCols<3>() = -J_pi * hat(q);
  const Mat23 J_pi_R = J_pi * R;
  out->J_host.leftCols<3>() = -inv_depth_per_m * J_pi_R;
  out->J_host.rightCols<3>() = J_pi_R * hat(b);
  out->J_inv_depth = J_pi * T_target_host.translation();
  return true;
}

}  // namespace uno
