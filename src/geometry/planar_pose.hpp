// From a homography to one relative pose: decomposition, physical
// plausibility (the plane in front of the reference camera along every
// inlier's ray; for the homography's own points that is also cheirality in
// both views), and epipolar support over all correspondences, which breaks
// the remaining two-fold ambiguity when some points are off the plane.
#pragma once

#include <cstdint>
#include <span>

#include "geometry/essential.hpp"

namespace uno {

struct PlanarPoseParams {
  double essential_threshold_sq = 0;  // Sampson threshold for the epipolar support
  // A homography inlier contradicts a decomposition when the plane it
  // implies is behind the reference camera along the point's ray:
  // n^T x_ref < -visibility_margin |x_ref|. The margin (0.5 deg) keeps noise
  // on points near the plane's horizon from contradicting the true motion.
  double visibility_margin = 0.0087;
  // A decomposition is physical if no more of the inliers contradict it
  // than contradict the best one, and at most this fraction.
  double max_contradicting_fraction = 0.1;
  // Between two physical decompositions, the off-plane points decide: the
  // points outside the homography's inliers that fit each one's epipolar
  // geometry (Sampson below the threshold). The winner must lead by at
  // least this many points and by two standard deviations of the counts
  // (Poisson), and its support must be real structure, not outliers that
  // fit by chance: at least this fraction of the homography's inliers.
  int min_decisive_points = 5;
  double min_off_plane_fraction = 0.05;
};

struct PlanarPose {
  bool ok = false;
  bool pure_rotation = false;           // H is a rotation: no translation, no plane
  bool ambiguous = false;               // two physical solutions with similar support
  double alternative_rotation_deg = 0;  // angle between the two rotations when ambiguous
  PoseCandidate pose;                   // t unit norm (zero for a pure rotation)
  Vec3 n_ref = Vec3::UnitZ();
  double translation_over_depth = 0;  // |t| / d
  int contradicting = 0;              // homography inliers that contradict the chosen motion
  int off_plane_support = 0;          // non-inliers of H that fit the chosen motion's epipolar geometry
};

// H from RANSAC/refinement (any sign and scale); h_mask its inliers.
PlanarPose choose_planar_pose(const Mat3& H, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                              std::span<const std::uint8_t> h_mask, const PlanarPoseParams& params);

}  // namespace uno
