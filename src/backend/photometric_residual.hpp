// Photometric residual of one point between its host and one target
// keyframe, over the residual pattern (photometric_pattern.hpp), with
// analytic Jacobians.
//
// The point has an inverse depth d (as the landmarks,
// inverse_depth_reprojection.hpp) shared by its pattern pixels; pattern
// pixel i with host bearing xy_i lands in the target at
// uv_i = s * distort(pi(q_i)), q_i = R_th (xy_i, 1) + d t_th, on the pyramid
// level of scale s = 2^-l. Each keyframe k has an affine brightness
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
using PatternGradients = std::array<Vec2, kPatternPixels>;

struct PhotometricLinearization {
  PatternValues residual{};
  // d r_i / d uv_i: the target's gradient at each pattern pixel's warp.
  PatternGradients gradient{};
  // d uv_i / d (xi_host, xi_target, d), pixel by pixel.
  std::array<Mat26, kPatternPixels> J_uv_host{};
  std::array<Mat26, kPatternPixels> J_uv_target{};
  std::array<Vec2, kPatternPixels> J_uv_inv_depth{};
  // d r_i / d (a_h, b_h, a_t, b_t).
  std::array<Vec4, kPatternPixels> J_brightness{};
};

// The host bearings of a point's pattern pixels on one level: each pixel is
// warped on its own (with the point's inverse depth: a fronto-parallel
// patch), so the pattern rotates and scales with the view as it should.
using PatternBearings = std::array<Vec2, kPatternPixels>;

// Bearings of the pattern around level-0 pixel uv0 on the level of scale s;
// false when the camera cannot undistort one of them.
inline bool pattern_bearings(const Camera& camera, const Vec2& uv0, double level_scale, PatternBearings* xy) {
  for (int i = 0; i < kPatternPixels; ++i) {
    const PatternOffset& o = kPattern[static_cast<std::size_t>(i)];
    const Vec2 uv = uv0 + Vec2(o.dx, o.dy) / level_scale;
    if (!camera.undistort(uv, &(*xy)[static_cast<std::size_t>(i)])) return false;
  }
  return true;
}

// The centre of the point in the target level (uv_l); false when it is
// behind the target, outside the camera model, or its pattern would read
// beyond the level's border.
inline bool photometric_centre(const SE3& T_target_host, const Vec2& xy_host, double inv_depth_per_m,
                               const Camera& camera, double level_scale, const ImageView& target, Vec2* uv_l) {
  const Vec3 q = inverse_depth_point_in_target(T_target_host, xy_host, inv_depth_per_m);
  if (!is_projectable(q)) return false;
  Vec2 uv0;
  if (!camera.distort(project_normalized(q), &uv0)) return false;
  *uv_l = level_scale * uv0;
  return readable(target, uv_l->x(), uv_l->y(), kPatternReachPx);
}

// Where pattern pixel xy of the host lands in the target level; false as
// photometric_centre (with the reach of one sample).
inline bool pattern_pixel_in_target(const SE3& T_target_host, const Vec2& xy, double inv_depth_per_m,
                                    const Camera& camera, double level_scale, const ImageView& target, Vec2* uv_l,
                                    Mat22* J_uv_xy = nullptr) {
  const Vec3 q = inverse_depth_point_in_target(T_target_host, xy, inv_depth_per_m);
  if (!is_projectable(q)) return false;
  Vec2 uv0;
  if (!camera.distort(project_normalized(q), &uv0, J_uv_xy)) return false;
  *uv_l = level_scale * uv0;
  return readable(target, uv_l->x(), uv_l->y(), 2);
}

// Predicted target intensity of host pixel value I_h.
inline double predicted_intensity(double host_value, const Brightness& host, const Brightness& target, double gain) {
  return gain * (host_value - host.b) + target.b;
}

// Residuals (and, optionally, the target's gradients); false when a pattern
// pixel is behind the target or unreadable.
inline bool photometric_residual(const SE3& T_target_host, const PatternBearings& xy, double inv_depth_per_m,
                                 const PatternValues& host_values, const Brightness& host, const Brightness& target,
                                 const Camera& camera, double level_scale, const ImageView& image,
                                 PatternValues* residual, PatternGradients* gradient = nullptr) {
  const double gain = det_exp(target.a - host.a);
  for (int i = 0; i < kPatternPixels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    Vec2 uv;
    if (!pattern_pixel_in_target(T_target_host, xy[k], inv_depth_per_m, camera, level_scale, image, &uv)) return false;
    double value;
    if (gradient != nullptr) {
      const IntensitySample s = sample_intensity(image, uv.x(), uv.y());
      value = s.value;
      (*gradient)[k] = Vec2(s.du, s.dv);
    } else {
      value = sample_value(image, uv.x(), uv.y());
    }
    (*residual)[k] = value - predicted_intensity(host_values[k], host, target, gain);
  }
  return true;
}

// Residuals and Jacobians; false (out partly written) as photometric_residual.
inline bool linearize_photometric(const SE3& T_target_host, const PatternBearings& xy, double inv_depth_per_m,
                                  const PatternValues& host_values, const Brightness& host, const Brightness& target,
                                  const Camera& camera, double level_scale, const ImageView& image,
                                  PhotometricLinearization* out) {
  const double gain = det_exp(target.a - host.a);
  for (int i = 0; i < kPatternPixels; ++i) {
    const std::size_t k = static_cast<std::size_t>(i);
    Vec2 uv;
    Mat22 J_uv_xy;
    if (!pattern_pixel_in_target(T_target_host, xy[k], inv_depth_per_m, camera, level_scale, image, &uv, &J_uv_xy))
      return false;
    // d xy / d (...) as the reprojection residual has them, then through the lens and the level.
    InverseDepthLinearization lin;
    if (!linearize_inverse_depth(T_target_host, xy[k], inv_depth_per_m, Vec2::Zero(), &lin)) return false;
    const Mat22 J = level_scale * J_uv_xy;
    out->J_uv_host[k] = J * lin.J_host;
    out->J_uv_target[k] = J * lin.J_target;
    out->J_uv_inv_depth[k] = J * lin.J_inv_depth;
    const IntensitySample s = sample_intensity(image, uv.x(), uv.y());
    const double scaled = gain * (host_values[k] - host.b);  // d I_t^ / d a_t
    out->residual[k] = s.value - (scaled + target.b);
    out->gradient[k] = Vec2(s.du, s.dv);
    out->J_brightness[k] = Vec4(scaled, gain, -scaled, -1.0);
  }
  return true;
}

}  // namespace uno
