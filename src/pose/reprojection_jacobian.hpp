// Normalised reprojection residual and its analytic Jacobians.
//
// Residual of one observation: r = pi(T_cam_world * p_world) - xy_obs, with
// pi(p) = (x/z, y/z) the normalised pinhole projection. The pose Jacobian is
// taken w.r.t. the left perturbation used throughout uno,
//   T_cam_world' = exp(xi) * T_cam_world,  xi = (rho, phi),
// so d p_cam / d xi = [I, -hat(p_cam)] at xi = 0. Shared by PnP refinement,
// multi-view triangulation and the sliding-window bundle adjustment.
#pragma once

#include <Eigen/Core>

#include "uno/se3.hpp"

namespace uno {

using Mat23 = Eigen::Matrix<double, 2, 3>;
using Mat26 = Eigen::Matrix<double, 2, 6>;

// Points nearer than this to the camera plane (or behind it) are not
// projected: the projection and its Jacobian blow up as z -> 0.
constexpr double kMinProjectionDepth_m = 1e-6;

inline bool is_projectable(const Vec3& p_cam) { return p_cam.z() > kMinProjectionDepth_m; }

inline Vec2 project_normalized(const Vec3& p_cam) { return p_cam.head<2>() / p_cam.z(); }

// d pi / d p_cam.
inline Mat23 projection_jacobian(const Vec3& p_cam) {
  const double z_inv = 1.0 / p_cam.z();
  const double x_norm = p_cam.x() * z_inv;
  const double y_norm = p_cam.y() * z_inv;
  Mat23 J;
  J << z_inv, 0.0, -x_norm * z_inv,  //
      0.0, z_inv, -y_norm * z_inv;
  return J;
}

// d r / d xi for the left perturbation of T_cam_world, written out
// (projection_jacobian(p_cam) * [I, -hat(p_cam)]) so it costs a handful of
// multiplies per observation.
inline Mat26 reprojection_jacobian_pose(const Vec3& p_cam) {
  const double z_inv = 1.0 / p_cam.z();
  const double x_norm = p_cam.x() * z_inv;
  const double y_norm = p_cam.y() * z_inv;
  const double xy = x_norm * y_norm;
  Mat26 J;
  J << z_inv, 0.0, -x_norm * z_inv, -xy, 1.0 + x_norm * x_norm, -y_norm,  //
      0.0, z_inv, -y_norm * z_inv, -(1.0 + y_norm * y_norm), xy, x_norm;
  return J;
}

// d r / d p_world (the landmark block for triangulation and BA).
inline Mat23 reprojection_jacobian_point(const Mat3& R_cam_world, const Vec3& p_cam) {
  return projection_jacobian(p_cam) * R_cam_world;
}

// Residual and pose Jacobian of one observation; false when the point is
// not in front of the camera (outputs untouched).
inline bool linearize_reprojection(const SE3& T_cam_world, const Vec3& p_world, const Vec2& xy_obs,
                                   Vec2* residual, Mat26* J_pose) {
  const Vec3 p_cam = T_cam_world * p_world;
  if (!is_projectable(p_cam)) return false;
  *residual = project_normalized(p_cam) - xy_obs;
  *J_pose = reprojection_jacobian_pose(p_cam);
  return true;
}

}  // namespace uno
