// Residual tying a landmark's inverse depth to an affine-invariant depth
// prior d^ of its host keyframe (e.g. a monocular depth network's output):
//   metric depth predicted by the host's affine map   m = A * d^ + B
//   r = sqrt(weight) * (inv_depth - 1 / m).
// In inverse depth (not depth) so that it sits on the same unknown the
// reprojection residuals use, and far points (small inv_depth) weigh less.
#pragma once

#include <cmath>

#include "uno/se3.hpp"

namespace uno {

struct DepthPriorLinearization {
  double residual = 0.0;
  double J_inv_depth = 0.0;  // d r / d inv_depth
  Vec2 J_affine = Vec2::Zero();  // d r / d (A, B)
};

// False (out untouched) when the predicted depth m is not positive.
inline bool linearize_depth_prior(double inv_depth_per_m, double prior_depth, double affine_scale,
                                  double affine_shift_m, double weight, DepthPriorLinearization* out) {
  const double metric_depth_m = affine_scale * prior_depth + affine_shift_m;
  if (!(metric_depth_m > 0.0)) return false;
  const double sqrt_weight = std::sqrt(weight);
  const double inv_m = 1.0 / metric_depth_m;
  out->residual = sqrt_weight * (inv_depth_per_m - inv_m);
  out->J_inv_depth = sqrt_weight;
  // d(-1/m)/dA = d^ / m^2, d(-1/m)/dB = 1 / m^2.
  out->J_affine = (sqrt_weight * inv_m * inv_m) * Vec2(prior_depth, 1.0);
  return true;
}

}  // namespace uno
