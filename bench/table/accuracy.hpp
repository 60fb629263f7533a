// Accuracy of an estimated trajectory against ground truth, with uno's own
// evaluation (include/uno/tools/eval.hpp), as `uno eval` computes it.
#pragma once

#include "run_metrics.hpp"
#include "uno/trajectory.hpp"

namespace uno::bench {

// Fills the ATE (Sim3) fields, and the KITTI t_err / r_err when the
// ground-truth path is at least kKittiMinPathM long. Leaves them unset when
// fewer than three poses pair up.
void evaluate_accuracy(const Trajectory& estimate, const Trajectory& groundtruth, RunMetrics* out);

}  // namespace uno::bench
