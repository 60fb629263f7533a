// RANSAC over the 4-point homography DLT with MSAC scoring on Sampson distances.
#pragma once

#include <cstdint>
#include <limits>
#include <span>

#include "core/prng.hpp"
#include "geometry/ransac.hpp"
#include "uno/se3.hpp"

namespace uno {

struct HomographyHypothesis {
  Mat3 H = Mat3::Zero();
  MsacScore score{std::numeric_limits<double>::infinity(), 0};
  int iterations = 0;
  bool valid() const { return score.inliers > 0; }
};

// MSAC cost of H on all points; gives up (returns cost >= bound) as soon as
// the running cost reaches bound.
MsacScore score_homography(const Mat3& H, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                           double bound);

// One hypothesise-and-verify step: draw 4, solve, keep the model in `best`
// if it scores better. Degenerate (collinear) samples count as a step.
// Returns true when `best` improved.
bool homography_ransac_step(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq, Prng& prng,
                            HomographyHypothesis& best);

// The full loop with the adaptive iteration bound. x are homogeneous
// normalised points, at least kHomographySampleSize of them.
// expected_inlier_ratio: the share of inliers a homography would have if
// the scene were planar (e.g. from the essential model's support). The loop
// stops once it has had the confidence to find such a plane, instead of
// running to max_iterations on a non-planar scene. 0: no expectation.
HomographyHypothesis ransac_homography(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                       const RansacParams& params, Prng& prng, double expected_inlier_ratio = 0);

// mask[i] = 1 where the squared (homography) Sampson distance is below threshold_sq;
// writes err2[i] when err2 is not empty. Returns the inlier count.
int classify_homography(const Mat3& H, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                        std::span<std::uint8_t> mask, std::span<double> err2 = {});

}  // namespace uno
