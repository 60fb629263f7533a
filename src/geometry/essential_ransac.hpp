// RANSAC over the five-point solver with MSAC scoring on Sampson distances.
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include "core/prng.hpp"
#include "geometry/ransac.hpp"
#include "uno/se3.hpp"

namespace uno {

struct EssentialHypothesis {
  Mat3 E = Mat3::Zero();
  MsacScore score{std::numeric_limits<double>::infinity(), 0};
  int iterations = 0;
  bool valid() const { return score.inliers > 0; }
};

// MSAC cost of E on all points; gives up (returns cost >= bound) as soon as
// the running cost reaches bound.
MsacScore score_essential(const Mat3& E, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                          double bound);

// One hypothesise-and-verify step: draw 5, solve, keep the best of the
// solutions in `best`. Returns true when `best` improved.
bool essential_ransac_step(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq, Prng& prng,
                           EssentialHypothesis& best);

// Local optimisation (LO-RANSAC, Chum et al. 2003): each new best model is
// refined on its own support and kept if that scores better. A minimal
// sample's model is only as good as its five points; without this the
// search settles for the first near-miss, and with many outliers a near-miss
// can sit in a valley where some outliers fit and some inliers do not.
struct LocalOptimization {
  std::span<std::uint8_t> scratch_mask;  // one entry per point
  double gate_threshold_sq = 0;          // support = Sampson below this
  double cauchy_scale = 0;               // see refine_essential_pose
  int lm_iterations = 5;
};

// The full loop with the adaptive iteration bound. x are homogeneous
// normalised points, at least kFivePointSampleSize of them. lo may be null.
EssentialHypothesis ransac_essential(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                     const RansacParams& params, Prng& prng, const LocalOptimization* lo = nullptr);

// mask[i] = 1 where the squared Sampson distance is below threshold_sq;
// writes err2[i] when err2 is not empty. Returns the inlier count.
int classify_essential(const Mat3& E, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                       std::span<std::uint8_t> mask, std::span<double> err2 = {});

}  // namespace uno
