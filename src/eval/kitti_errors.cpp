// KITTI odometry metrics, following the devkit's evaluate_odometry.cpp
// (Geiger et al., CVPR 2012) step by step, in double instead of float.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "uno/tools/eval.hpp"

namespace uno {
namespace {

// The devkit's constants: a segment starts every 10 frames (1 s at 10 Hz).
constexpr std::size_t kSegmentStepFrames = 10;
constexpr std::array<double, 8> kSegmentLengthsM = {100, 200, 300, 400, 500, 600, 700, 800};

// Cumulative ground-truth path length at every frame.
std::vector<double> trajectory_distances(const std::vector<SE3>& poses) {
  std::vector<double> dist(poses.size(), 0.0);
  for (std::size_t i = 1; i < poses.size(); ++i) {
    dist[i] = dist[i - 1] + (poses[i - 1].translation() - poses[i].translation()).norm();
  }
  return dist;
}

// First frame whose path distance exceeds the start's by more than len_m.
std::optional<std::size_t> last_frame_from_segment_length(const std::vector<double>& dist, std::size_t first,
                                                          double len_m) {
  for (std::size_t i = first; i < dist.size(); ++i) {
    if (dist[i] > dist[first] + len_m) return i;
  }
  return std::nullopt;
}

double rotation_error_rad(const SE3& pose_error) {
  const double d = 0.5 * (pose_error.rotation().trace() - 1.0);
  return std::acos(std::clamp(d, -1.0, 1.0));
}

}  // namespace

std::optional<KittiStats> compute_kitti_errors(const PosePairs& pairs) {
  if (pairs.est.size() != pairs.gt.size()) return std::nullopt;
  const std::vector<double> dist = trajectory_distances(pairs.gt);
  KittiStats stats;
  double sum_t_err = 0.0, sum_r_err = 0.0;  // per metre
  for (std::size_t first = 0; first < pairs.size(); first += kSegmentStepFrames) {
    for (const double len_m : kSegmentLengthsM) {
      const std::optional<std::size_t> last = last_frame_from_segment_length(dist, first, len_m);
      if (!last) continue;
      const SE3 delta_gt = pairs.gt[first].inverse() * pairs.gt[*last];
      const SE3 delta_est = pairs.est[first].inverse() * pairs.est[*last];
      // The devkit's order; inv(delta_gt) * delta_est is its inverse and has
      // the same rotation angle and translation norm.
      const SE3 pose_error = delta_est.inverse() * delta_gt;
      sum_r_err += rotation_error_rad(pose_error) / len_m;
      sum_t_err += pose_error.translation().norm() / len_m;
      ++stats.segments;
    }
  }
  if (stats.segments == 0) return std::nullopt;
  const auto n = static_cast<double>(stats.segments);
  stats.t_err_percent = 100.0 * sum_t_err / n;
  stats.r_err_deg_per_100m = sum_r_err / n * (180.0 / std::numbers::pi) * 100.0;
  return stats;
}

}  // namespace uno
