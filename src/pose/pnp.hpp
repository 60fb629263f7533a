// Absolute camera pose from 3-D world points and their normalised image
// observations: P3P inside RANSAC, then robust motion-only refinement with
// inlier re-classification. All buffers are sized by configure(); solve()
// and refine() do not allocate.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pose/pose_refine.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno {

constexpr int kMaxPnpPoints = 2048;
constexpr int kMinPnpPoints = 4;  // three for P3P plus one to choose among its solutions

struct PnpParams {
  // A point is an inlier when its reprojection error |r| (normalised units)
  // is below this: a chi-square test with 2 dof, so pick ~2.45 sigma for 95 %
  // (e.g. 2.45 * 0.5 px / f).
  double inlier_threshold_norm = 0.0;
  // Huber threshold of the refinement (normalised units); 0 takes
  // inlier_threshold_norm. Well below it, the refinement is close to least
  // absolute deviations over the inliers, which a few tracks that are off by
  // a pixel, still inliers, cannot pull.
  double huber_delta_norm = 0.0;
  int max_iterations = 200;  // RANSAC hypotheses at most
  double confidence = 0.999; // of having drawn one all-inlier sample (adaptive stop)
  int min_inliers = 12;
};

struct PnpResult {
  bool ok = false;
  SE3 T_cam_world;
  int inliers = 0;
  double rmse_norm = 0;  // RMS reprojection error over the inliers
  const char* reason = "";
  int ransac_iterations = 0;
  int refine_iterations = 0;  // LM iterations summed over the re-classification rounds
};

class PnpSolver {
 public:
  // max_points in [kMinPnpPoints, kMaxPnpPoints]; allocates the scratch masks once.
  Status configure(int max_points, const PnpParams& params);

  // RANSAC over P3P (seeded uno::Prng; same input -> identical output), then
  // refinement on the inliers. inlier_mask (length >= p_world.size()) gets
  // 1 for inliers, 0 otherwise; all zero on failure.
  PnpResult solve(std::span<const Vec3> p_world, std::span<const Vec2> xy, std::uint64_t seed,
                  std::span<std::uint8_t> inlier_mask);

  // Motion-only LM with Huber weights from T_cam_world_init over all
  // points, then re-classification and refinement on the inliers until the
  // inlier set settles. ok = false when too few inliers survive, which is
  // the tracker's cue to fall back to solve().
  PnpResult refine(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T_cam_world_init,
                   std::span<std::uint8_t> inlier_mask);

  const PnpParams& params() const { return params_; }
  int capacity() const { return max_points_; }

 private:
  const char* check_input(std::span<const Vec3> p_world, std::span<const Vec2> xy,
                          std::span<std::uint8_t> inlier_mask) const;
  // Truncated (MSAC) cost of a hypothesis; stops early once above cost_bound.
  double score(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T, double cost_bound,
               int* inliers) const;
  int classify(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T,
               std::span<std::uint8_t> mask) const;
  PnpResult refine_from_mask(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T_init,
                             std::span<std::uint8_t> inlier_mask);

  PnpParams params_;
  int max_points_ = 0;
  std::vector<std::uint8_t> active_mask_;  // points the current refinement round uses
  std::vector<std::uint8_t> next_mask_;    // re-classification result
};

}  // namespace uno
