// Trajectory evaluation, computed the way the field computes it:
//  - ATE: RMSE of position differences after a Umeyama alignment of the
//    estimate onto ground truth, Sim(3) (monocular: scale free) or SE(3).
//  - RPE: RMSE of relative-pose errors over a fixed frame offset.
//  - KITTI: the devkit's t_err (%) and r_err (deg/100 m), averaged over all
//    segments of 100, 200, ..., 800 m length starting every 10 frames.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "uno/result.hpp"
#include "uno/se3.hpp"
#include "uno/trajectory.hpp"

namespace uno {

// Estimate and ground truth poses paired one-to-one, in time order.
struct PosePairs {
  std::vector<TimeNs> t_ns;
  std::vector<SE3> est;
  std::vector<SE3> gt;
  std::size_t size() const { return est.size(); }
};

// Pairs each estimate with the ground-truth pose closest in time, if within
// max_dt_ns. Each ground-truth pose is used at most once.
PosePairs associate_by_time(const Trajectory& est, const Trajectory& gt, TimeNs max_dt_ns);
// Pairs by position in the files (KITTI poses files carry no time).
PosePairs associate_by_index(const Trajectory& est, const Trajectory& gt);

// p_gt ~= scale * R * p_est + t
struct Sim3 {
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
  double scale = 1.0;
  Vec3 apply(const Vec3& p) const { return scale * (R * p) + t; }
  SE3 apply(const SE3& T) const { return SE3(R * T.rotation(), apply(T.translation())); }
};

// Least-squares similarity (or rigid, with_scale = false) transform taking
// src onto dst (Umeyama 1991). Fewer than 3 points, or a set with fewer than
// 2 distinct positions, gives an error. Collinear points (a straight drive)
// leave the roll about the line unobservable: one of the equally good
// rotations is returned, and positions (hence ATE) are still exact.
Result<Sim3> umeyama_alignment(const std::vector<Vec3>& src, const std::vector<Vec3>& dst, bool with_scale);

// True if the points are one position up to rounding (what the alignment
// refuses): a trajectory that does not move, against which no ATE exists.
bool positions_coincide(const std::vector<Vec3>& points);

struct AteStats {
  std::size_t pairs = 0;
  double rmse_m = 0, mean_m = 0, median_m = 0, max_m = 0;
  Sim3 alignment;
};
Result<AteStats> compute_ate(const PosePairs& pairs, bool with_scale);

// The one-line ATE summary that `uno eval` and `uno run` print last, e.g.
//   "ATE 0.041234 m rmse (Sim3, scale 1.0234, 51 poses)"
// Tools read this line: keep its format stable.
std::string ate_summary_line(const AteStats& ate, bool with_scale);

struct RpeStats {
  std::size_t pairs = 0;
  int delta_frames = 1;
  double trans_rmse_m = 0;
  double rot_rmse_deg = 0;
};
// Translation errors are measured after applying the ATE scale, so a
// monocular estimate is judged in metres.
Result<RpeStats> compute_rpe(const PosePairs& pairs, int delta_frames, double scale);

// Scale drift of a monocular estimate (issue 25's definition): estimated
// over true path length in the first half of the pairs and in the second
// half (the middle pair ends one and starts the other); drift is second
// over first, 1 = none. Independent of the global scale, so unaligned
// estimates can be passed. Error: fewer than 4 pairs, or a half whose true
// path has zero length.
struct ScaleDrift {
  double length_ratio_first = 1.0;
  double length_ratio_second = 1.0;
  double drift = 1.0;
};
Result<ScaleDrift> compute_scale_drift(const PosePairs& pairs);
// "scale drift 1.0043 (path length ratio 0.9981 then 1.0024)"
std::string scale_drift_line(const ScaleDrift& drift);

struct KittiStats {
  std::size_t segments = 0;
  double t_err_percent = 0;
  double r_err_deg_per_100m = 0;
};
// nullopt when the ground-truth path is shorter than the shortest segment.
// Follows the devkit: segment start every 10 frames, lengths 100..800 m;
// the estimate is used as given (KITTI evaluates stereo/metric methods;
// pass an already scale-aligned estimate for monocular results).
std::optional<KittiStats> compute_kitti_errors(const PosePairs& pairs);

// Top view of the aligned estimate against ground truth, as a
// self-contained SVG file: the ground plane when the ground-truth cameras
// agree on a world down axis (KITTI: x/z; EuRoC: x/y), else the two axes of
// largest ground-truth extent (src/eval/plot_view.hpp); axes labelled.
// unaligned_note: empty for an aligned estimate (the legend gives its scale
// and ATE); else why there is no alignment (e.g. a trajectory that does not
// move), said in the legend instead. A trajectory that is a single point is
// drawn as one, in a plot 1 m across.
Status write_trajectory_svg(const std::string& path, const PosePairs& pairs, const Sim3& alignment,
                            const std::string& title, const std::string& unaligned_note = {});

}  // namespace uno
