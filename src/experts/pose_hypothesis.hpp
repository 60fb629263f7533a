// PoseHypothesis: what a pose expert answers for one edge (a pair of
// frames): the relative pose, how far to trust it, and a typed status.
//
// Convention: X_cur = R_cur_ref X_ref + t_cur_ref, with t of unit norm
// (monocular two-view geometry has no scale). An expert that knows the
// scale (a learned decoder's log-scale, the test oracle's ground truth)
// puts it in `scale`: the metric translation is scale * t_cur_ref.
#pragma once

#include <cstdint>
#include <optional>

#include "uno/se3.hpp"

namespace uno {

// The model the answer rests on (the geometric expert's GRIC choice).
enum class RelativePoseModel : std::uint8_t { kEssential, kHomography, kRotationOnly, kFailed };

const char* to_string(RelativePoseModel model);

// kPose and kRotationOnly are answers; every other value is a failure
// (model kFailed, zero confidence, no inliers).
enum class ExpertStatus : std::uint8_t {
  kPose,          // R and unit t
  kRotationOnly,  // R only: no translation observable, or too small to triangulate with
  kNotConfigured,
  kBadInput,  // mismatched lengths, capacity exceeded, non-finite coordinates
  kTooFewPoints,
  kTooFewInliers,
  kDegenerate,             // the inliers do not fix a rotation
  kAmbiguousPlane,         // two plane decompositions fit equally well
  kNoPlanarDecomposition,  // a planar scene without a physically possible decomposition
  kCheirality,             // too few inliers in front of both cameras
  kNoAnswer,               // the expert has nothing for this edge (e.g. no features for these frames)
};

const char* to_string(ExpertStatus status);

struct PoseHypothesis {
  ExpertStatus status = ExpertStatus::kNotConfigured;
  RelativePoseModel model = RelativePoseModel::kFailed;
  Mat3 R_cur_ref = Mat3::Identity();
  Vec3 t_cur_ref = Vec3::Zero();  // unit norm (zero for kRotationOnly and failures)
  std::optional<double> scale;    // metres per unit of t_cur_ref; none from geometry alone
  int points = 0;                 // correspondences the expert was given
  int inliers = 0;
  // In [0, 1]. The geometric expert's: inlier ratio x parallax (saturating
  // at 3x min_parallax_deg) x model-selection margin (GRIC difference per
  // point, 0.5 when tied). For kRotationOnly it is the trust in R alone:
  // t is unknown, not zero.
  double confidence = 0;
  double median_parallax_deg = 0;  // median angle between the rays of the inliers
  bool planar = false;             // a homography explains the inliers (scene plane or rotation)
  bool low_parallax = false;
  // Human-readable detail for logs and tests: why a failure, or why a
  // fallback model was chosen; "" for a plain answer. Points into the
  // expert: valid until its next propose().
  const char* reason = "";

  bool answered() const { return status == ExpertStatus::kPose || status == ExpertStatus::kRotationOnly; }
  double inlier_ratio() const { return points > 0 ? static_cast<double>(inliers) / points : 0.0; }
};

}  // namespace uno
