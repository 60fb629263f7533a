// Photometric residual of one point between its host and one target
// keyframe, over the residual pattern (photometric_pattern.hpp), with
// analytic Jacobians.
//
// The point has a fixed normalised bearing xy in the host and an inverse
// depth d (as the landmarks, inverse_depth_reprojection.hpp); its centre in
// the target is uv_l = s * distort(pi(q)), q = R_th (xy, 1) + d t_th, on the
// pyramid level of scale s = 2^-l. Each keyframe k has an affine brightness
// (a_k, b_k): its image is I_k = e^(a_k) L + b_k of a scene radiance L, so
// the host's pixel predicts the target's as
//   I_t^ = e^(a_t - a_h) (I_h - b_h) + b_t,   r_i = I_t(uv_l + o_i) - I_t^_i,
// intensities in [0, 1]. DSO's model; it absorbs exposure and gain changes
// that the L1 share of the training loss would otherwise read as error.
#pragma once

#include <array>

#include <Eigen/Core>

#include "backend/inverse_depth_reprojection.hpp"
#include "backend/keyframe_image.hpp"
#include "backend/photometric_pattern.hpp"
#include "core/det_math.hpp"
#include "uno/camera/camera.hpp"

namespace uno {

using Vec4 = Eigen::Matrix<double, 4, 1>;

struct Brightness {
  double a = 0.0;  // log gain
  double b = 0.0;  // offset, intensity units [0, 1]
};

using PatternValues = std::array<double, kPatternPixels>;

struct PhotometricLinearization {
  PatternValues residual{};
  // d r_i / d uv_l: the target's gradient at each pattern pixel.
  std::array<Vec2, kPatternPixels> gradient{};
  // d uv_l / d (xi_host, xi_target, d): shared by the pattern (the centre's).
  Mat26 J_uv_host = Mat26::Zero();
  Mat26 J_uv_target = Mat26::Zero();
  Vec2 J_uv_inv_depth = Vec2::Zero();
  // d r_i / d (a_h, b_h, a_t, b_t).
  std::array<Vec4, kPatternPixels> J_brightness{};
};

// The centre of the point in the target level (uv_l); false when it is
// behind the target, outside the camera model, or its pattern would read
// beyond the level's border.
inline bool photometric_centre(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m,
                               const Camera& camera, double level_scale, const ImageView& target, Vec2* uv_l,
                               Vec3* q_out = nullptr, Mat22* J_uv_xy = nullptr) {
  const Vec3 q = inverse_depth_point_in_target(T_target_host, xy_host, inv_depth_per_m);
  if (!is_projectable(q)) return false;
  Vec2 uv0;
  if (!camera.distort(project_normalized(q), &uv0, J_uv_xy)) return false;
  *uv_l = level_scale * uv0;
  if (q_out != nullptr) *q_out = q;
  return readable(target, uv_l->x(), uv_l->y(), kPatternReachPx);
}

// Predicted target intensity of host pixel value I_h.
inline double predicted_intensity(double host_value, const Brightness& host, const Brightness& target,
                                  double gain) {
  return gain * (host_value - host.b) + target.b;
}

// Residuals only; false as photometric_centre.
inline bool photometric_residual(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m,
                                 const PatternValues& host_values, const Brightness& host, const Brightness& target,
                                 const Camera& camera, double level_scale, const ImageView& image,
                                 PatternValues* residual) {
  Vec2 uv;
  if (!photometric_centre(T_target_host, xy_host, inv_depth_per_m, camera, level_scale, image, &uv)) return false;
  const double gain = det_exp(target.a - host.a);
  for (int i = 0; i < kPatternPixels; ++i) {
    const PatternOffset& o = kPattern[static_cast<std::size_t>(i)];
    const double value = sample_intensity(image, uv.x() + o.dx, uv.y() + o.dy).value;
    (*residual)[static_cast<std::size_t>(i)] =
        value - predicted_intensity(host_values[static_cast<std::size_t>(i)], host, target, gain);
  }
  return true;
}

// Residuals and Jacobians; false (out untouched) as photometric_centre.
inline bool linearize_photometric(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m,
                                  const PatternValues& host_values, const Brightness& host,
                                  const Brightness& target, const Camera& camera, double level_scale,
                                  const ImageView& image, PhotometricLinearization* out) {
  Vec2 uv;
  Vec3 q;
  Mat22 J_uv_xy;
  if (!photometric_centre(T_target_host, xy_host, inv_depth_per_m, camera, level_scale, image, &uv, &q, &J_uv_xy))
    return false;
  // d xy / d (...) as the reprojection residual has them, then through the lens and the level.
  InverseDepthLinearization lin;
  if (!linearize_inverse_depth(T_target_host, xy_host, inv_depth_per_m, Vec2::Zero(), &lin)) return false;
  const Mat22 J = level_scale * J_uv_xy;
  out->J_uv_host = J * lin.J_host;
  out->J_uv_target = J * lin.J_target;
  out->J_uv_inv_depth = J * lin.J_inv_depth;
  const double gain = det_exp(target.a - host.a);
  for (int i = 0; i < kPatternPixels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    const PatternOffset& o = kPattern[k];
    const IntensitySample s = sample_intensity(image, uv.x() + o.dx, uv.y() + o.dy);
    const double scaled = gain * (host_values[k] - host.b);  // d I_t^ / d a_t
    out->residual[k] = s.value - (scaled + target.b);
    out->gradient[k] = Vec2(s.du, s.dv);
    out->J_brightness[k] = Vec4(scaled, gain, -scaled, -1.0);
  }
  return true;
}

}  // namespace uno
