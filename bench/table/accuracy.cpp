#include "accuracy.hpp"

#include <cstdio>

#include "uno/tools/eval.hpp"

namespace uno::bench {
namespace {

// Pairing tolerance: half a frame at 30 Hz. Estimates carry the frames' own
// timestamps, so a correct pair is exact; this only tolerates text rounding.
constexpr TimeNs kMaxPairingDtNs = 16'000'000;
// The KITTI devkit's shortest segment: shorter paths have no t_err / r_err.
constexpr double kKittiMinPathM = 100.0;

double path_length_m(const std::vector<SE3>& poses) {
  double length_m = 0;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    length_m += (poses[i].translation() - poses[i - 1].translation()).norm();
  }
  return length_m;
}

}  // namespace

void evaluate_accuracy(const Trajectory& estimate, const Trajectory& groundtruth, RunMetrics* out) {
  PosePairs pairs = associate_by_time(estimate, groundtruth, kMaxPairingDtNs);
  out->gt_length_m = path_length_m(pairs.gt);
  const bool with_scale = true;  // monocular: Sim(3)
  const auto ate = compute_ate(pairs, with_scale);
  if (!ate.ok()) {
    std::snprintf(out->accuracy_note, sizeof out->accuracy_note, "%zu pairs: %s", pairs.size(),
                  ate.error().message.c_str());
    return;
  }
  out->has_ate = true;
  out->ate_rmse_m = ate->rmse_m;
  out->ate_scale = ate->alignment.scale;
  out->ate_pairs = ate->pairs;
  if (out->gt_length_m < kKittiMinPathM) return;
  // The devkit judges metric estimates: give it the scale-aligned one.
  for (SE3& pose : pairs.est) pose = ate->alignment.apply(pose);
  if (const auto kitti = compute_kitti_errors(pairs)) {
    out->has_kitti = true;
    out->kitti_t_err_percent = kitti->t_err_percent;
    out->kitti_r_err_deg_per_100m = kitti->r_err_deg_per_100m;
  }
}

}  // namespace uno::bench
