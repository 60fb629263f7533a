// What the geometric expert returns for one pair of frames, and its knobs.
//
// Convention: X_cur = R_cur_ref X_ref + t_cur_ref (t unit norm: monocular
// two-view geometry has no scale).
#pragma once

#include <cstdint>

#include "uno/se3.hpp"

namespace uno {

enum class RelativePoseModel : std::uint8_t { kEssential, kHomography, kRotationOnly, kFailed };

const char* to_string(RelativePoseModel model);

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

struct RelativePose {
  RelativePoseModel model = RelativePoseModel::kFailed;
  Mat3 R_cur_ref = Mat3::Identity();
  Vec3 t_cur_ref = Vec3::Zero();  // unit norm (zero for kRotationOnly and kFailed)
  int inliers = 0;
  // In [0, 1]: inlier ratio x parallax (saturating at 3x min_parallax_deg) x
  // model-selection margin (GRIC difference per point, 0.5 when tied).
  // For kRotationOnly it is the trust in R alone: t is unknown, not zero.
  double confidence = 0;
  double median_parallax_deg = 0;  // median angle between the rays of the inliers
  bool planar = false;             // the homography explains the inliers (scene plane or rotation)
  bool low_parallax = false;
  // Why kFailed, or why a fallback model was chosen; "" for a plain essential
  // result. Points into the expert: valid until its next estimate().
  const char* reason = "";
};

}  // namespace uno
