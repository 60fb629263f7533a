// Relative pose error: drift over a fixed number of frames, independent of
// where the estimate is in the world.
#include <cmath>
#include <numbers>

#include "uno/tools/eval.hpp"

namespace uno {

Result<RpeStats> compute_rpe(const PosePairs& pairs, int delta_frames, double scale) {
  if (delta_frames < 1) return usage_error("RPE delta must be >= 1 frame, got " + std::to_string(delta_frames));
  if (!std::isfinite(scale) || !(scale > 0.0)) return input_error("RPE: scale must be finite and > 0");
  if (pairs.est.size() != pairs.gt.size()) return input_error("RPE: estimate and ground truth counts differ");
  const auto delta = static_cast<std::size_t>(delta_frames);
  if (pairs.size() <= delta) {
    return input_error("RPE over " + std::to_string(delta) + " frames needs more than " + std::to_string(delta) +
                       " matched poses, got " + std::to_string(pairs.size()));
  }
  double sum_sq_t = 0.0, sum_sq_r = 0.0;
  const std::size_t n = pairs.size() - delta;
  for (std::size_t i = 0; i < n; ++i) {
    const SE3 T_gt_i_j = pairs.gt[i].inverse() * pairs.gt[i + delta];
    SE3 T_est_i_j = pairs.est[i].inverse() * pairs.est[i + delta];
    T_est_i_j.translation() *= scale;  // the global rotation/translation of the alignment cancels here
    const SE3 error = T_gt_i_j.inverse() * T_est_i_j;
    sum_sq_t += error.translation().squaredNorm();
    const double r_deg = rotation_angle_rad(error.rotation()) * (180.0 / std::numbers::pi);
    sum_sq_r += r_deg * r_deg;
  }
  RpeStats stats;
  stats.pairs = n;
  stats.delta_frames = delta_frames;
  stats.trans_rmse_m = std::sqrt(sum_sq_t / static_cast<double>(n));
  stats.rot_rmse_deg = std::sqrt(sum_sq_r / static_cast<double>(n));
  return stats;
}

}  // namespace uno
