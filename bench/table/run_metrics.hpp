// What one forked child reports back about one (sequence, pipeline) run.
// Plain data of fixed size: the child writes it into a pipe and the parent,
// the same executable, reads it back; nothing here outlives the process run.
#pragma once

#include <cstdint>

#include "uno/stage_profile.hpp"

namespace uno::bench {

constexpr int kMessageCapacity = 240;

struct RunMetrics {
  bool ok = false;
  char error[kMessageCapacity] = {};  // why ok is false

  std::uint64_t frames = 0;
  std::uint64_t with_pose = 0;
  int width = 0, height = 0;

  double cpu_ms_median = 0, cpu_ms_p99 = 0;
  double wall_ms_median = 0, wall_ms_p99 = 0;
  double duration_s = 0;         // the sequence's own span
  double processing_wall_s = 0;  // every frame and finish()
  double realtime_factor = 0;    // duration_s / processing_wall_s

  bool allocations_counted = false;  // false: the counter does not see this process's malloc
  std::uint64_t allocations = 0;
  std::uint64_t counted_frames = 0;
  double allocations_per_frame = 0;

  double frames_mb = 0;     // decoded frames held in memory (part of the peak)
  double rss_start_mb = 0;  // resident set when the pipeline is created (frames loaded)
  double peak_rss_mb = 0;   // filled in by the parent from wait4()
  double pipeline_rss_mb = 0;  // peak_rss_mb - rss_start_mb: what the pipeline added

  bool has_stages = false;  // uno only: CPU time per VO stage (uno::Odometry::stage_profile)
  StageProfile stages{};

  bool has_ate = false;
  char accuracy_note[kMessageCapacity] = {};  // why there is no ATE (no ground truth, evaluation refused)
  double ate_rmse_m = 0, ate_scale = 0;
  std::uint64_t ate_pairs = 0;
  double gt_length_m = 0;
  bool has_kitti = false;
  double kitti_t_err_percent = 0, kitti_r_err_deg_per_100m = 0;
};

}  // namespace uno::bench
