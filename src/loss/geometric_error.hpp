// The geometric (depth-consistency) error of UNO, SC-SfMLearner's
// normalised depth difference |D_i->j - D_j| / (D_i->j + D_j): frame i's
// depth carried into frame j by the relative pose, against frame j's own
// depth at the same pixel. Normalising by the sum makes it scale-free
// (monocular depth has no unit) and bounds it to [0, 1) for positive depths.
#pragma once

#include <cmath>

namespace uno::loss {

// Weights of the two terms in training and in the back-end: the paper's
// alpha = 1 (photometric) and beta = 0.1 (geometric).
inline constexpr double kPhotometricWeight = 1.0;
inline constexpr double kGeometricWeight = 0.1;

// depth_warped_m: D_i->j; depth_target_m: D_j; both > 0 (the caller skips
// pixels without depth). Any common unit.
template <typename T>
T geometric_error(T depth_warped_m, T depth_target_m) {
  return std::abs(depth_warped_m - depth_target_m) / (depth_warped_m + depth_target_m);
}

// The signed difference whose magnitude geometric_error is: the residual a
// Gauss-Newton solver squares (the back-end), differentiable at zero.
template <typename T>
T geometric_residual(T depth_warped_m, T depth_target_m) {
  return (depth_warped_m - depth_target_m) / (depth_warped_m + depth_target_m);
}

}  // namespace uno::loss
