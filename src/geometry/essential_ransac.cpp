#include "geometry/essential_ransac.hpp"

#include "geometry/cheirality.hpp"
#include "geometry/essential.hpp"
#include "geometry/essential_refinement.hpp"
#include "geometry/five_point.hpp"

namespace uno {

MsacScore score_essential(const Mat3& E, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                          double bound) {
  return msac_score([&](std::size_t i) { return essential_sampson_sq(E, x_ref[i], x_cur[i]); }, x_ref.size(), threshold_sq,
                    bound);
}

bool essential_ransac_step(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq, Prng& prng,
                           EssentialHypothesis& best) {
  Vec3 r[kFivePointSampleSize], c[kFivePointSampleSize];
  draw_correspondences(prng, x_ref, x_cur, r, c);
  Mat3 solutions[kFivePointMaxSolutions];
  const int count = solve_five_point(r, c, solutions);
  bool improved = false;
  for (int s = 0; s < count; ++s) {
    const MsacScore score = score_essential(solutions[s], x_ref, x_cur, threshold_sq, best.score.cost);
    if (score.cost < best.score.cost) {
      best.E = solutions[s];
      best.score = score;
      improved = true;
    }
  }
  return improved;
}

namespace {

// Returns true when the refined model replaced `best`.
bool locally_optimise(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                      const LocalOptimization& lo, EssentialHypothesis& best) {
  const std::span<std::uint8_t> mask = lo.scratch_mask.first(x_ref.size());
  classify_essential(best.E, x_ref, x_cur, lo.gate_threshold_sq, mask);
  PoseCandidate pose = choose_essential_pose(best.E, x_ref, x_cur, mask).pose;
  keep_in_front(pose, x_ref, x_cur, mask);
  LmOptions options;
  options.max_iterations = lo.lm_iterations;
  refine_essential_pose(x_ref, x_cur, mask, pose, options, lo.cauchy_scale);
  const Mat3 E = essential_from_pose(pose.R_cur_ref, pose.t_cur_ref);
  const MsacScore score = score_essential(E, x_ref, x_cur, threshold_sq, best.score.cost);
  if (!(score.cost < best.score.cost)) return false;
  best.E = E;
  best.score = score;
  return true;
}

}  // namespace

EssentialHypothesis ransac_essential(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                     const RansacParams& params, Prng& prng, const LocalOptimization* lo) {
  EssentialHypothesis best;
  const int n = static_cast<int>(x_ref.size());
  if (n < kFivePointSampleSize) return best;
  int needed = params.max_iterations;
  for (int it = 0; it < needed; ++it) {
    ++best.iterations;
    if (essential_ransac_step(x_ref, x_cur, params.threshold_sq, prng, best)) {
      if (lo != nullptr) locally_optimise(x_ref, x_cur, params.threshold_sq, *lo, best);
      needed = adaptive_iterations(static_cast<double>(best.score.inliers) / n, kFivePointSampleSize, params);
    }
  }
  return best;
}

int classify_essential(const Mat3& E, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                       std::span<std::uint8_t> mask, std::span<double> err2) {
  return classify_by_error([&](std::size_t i) { return essential_sampson_sq(E, x_ref[i], x_cur[i]); }, threshold_sq,
                           mask.first(x_ref.size()), err2);
}

}  // namespace uno
