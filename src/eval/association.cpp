// Pairing estimate poses with ground-truth poses.
#include <algorithm>
#include <cstdint>
#include <numeric>
#include <optional>

#include "uno/tools/eval.hpp"

namespace uno {
namespace {

// Indices of the poses in time order (stable: equal stamps keep file order),
// so that unsorted files still associate correctly.
std::vector<std::size_t> time_order(const Trajectory& trajectory) {
  std::vector<std::size_t> order(trajectory.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return trajectory[a].t_ns < trajectory[b].t_ns; });
  return order;
}

TimeNs abs_dt(TimeNs a, TimeNs b) { return a > b ? a - b : b - a; }

struct Candidate {
  std::size_t est = 0;  // index into est
  std::size_t gt = 0;   // index into gt
  TimeNs dt_ns = 0;     // |t_est - t_gt|
};

void append_pair(PosePairs& pairs, const Trajectory& est, const Trajectory& gt, const Candidate& c) {
  pairs.t_ns.push_back(est[c.est].t_ns);
  pairs.est.push_back(est[c.est].T_world_cam);
  pairs.gt.push_back(gt[c.gt].T_world_cam);
}

}  // namespace

// Each estimate first finds its nearest ground-truth pose (ties go to the
// earlier one). In time order that choice never moves backwards, so when
// several estimates pick the same ground-truth pose, keeping only the
// closest of them yields pairs that are one-to-one and monotone in both
// sequences (the greedy global matching of TUM's associate.py can cross).
PosePairs associate_by_time(const Trajectory& est, const Trajectory& gt, TimeNs max_dt_ns) {
  PosePairs pairs;
  if (est.empty() || gt.empty() || max_dt_ns < 0) return pairs;
  const std::vector<std::size_t> est_order = time_order(est);
  const std::vector<std::size_t> gt_order = time_order(gt);

  std::size_t g = 0;  // position in gt_order
  std::optional<Candidate> held;  // best claimant of the current gt pose
  for (const std::size_t e : est_order) {
    const TimeNs t = est[e].t_ns;
    while (g + 1 < gt_order.size() && abs_dt(gt[gt_order[g + 1]].t_ns, t) < abs_dt(gt[gt_order[g]].t_ns, t)) ++g;
    const Candidate c{e, gt_order[g], abs_dt(gt[gt_order[g]].t_ns, t)};
    if (held && held->gt == c.gt) {
      if (c.dt_ns < held->dt_ns) held = c;
      continue;
    }
    if (held && held->dt_ns <= max_dt_ns) append_pair(pairs, est, gt, *held);
    held = c;
  }
  if (held && held->dt_ns <= max_dt_ns) append_pair(pairs, est, gt, *held);
  return pairs;
}

PosePairs associate_by_index(const Trajectory& est, const Trajectory& gt) {
  PosePairs pairs;
  const std::size_t n = std::min(est.size(), gt.size());
  for (std::size_t i = 0; i < n; ++i) append_pair(pairs, est, gt, Candidate{i, i, 0});
  return pairs;
}

}  // namespace uno
