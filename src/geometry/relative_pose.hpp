// What the geometric expert returns for one pair of frames, and its knobs.
//
// Convention: X_cur = R_cur_ref X_ref + t_cur_ref (t unit norm: monocular
// two-view geometry has no scale).
#pragma once

#include "experts/pose_hypothesis.hpp"

namespace uno {

struct RelativePoseParams {
  // Inlier threshold on the Sampson distance in normalised image units, e.g.
  // 1 px / focal. The homography's threshold is scaled by
  // sqrt(chi2_2 / chi2_1) at 95 % because its error has two degrees of freedom.
  double inlier_threshold_norm = 1.0 / 500.0;
  int max_iterations = 500;   // per RANSAC (essential and homography each)
  double confidence = 0.999;  // of drawing one all-inlier sample
  int min_inliers = 20;
  double min_parallax_deg = 1.0;   // median ray angle below this: rotation only
  double min_inlier_ratio = 0.25;  // fewer inliers than this fraction of the points: failed
  int refine_iterations = 10;      // Levenberg-Marquardt iterations per refinement
};

// The geometric expert answers with the hypothesis every expert gives
// (experts/pose_hypothesis.hpp); scale is always empty.
using RelativePose = PoseHypothesis;

}  // namespace uno
