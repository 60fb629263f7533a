#include "geometry/homography_ransac.hpp"

#include <algorithm>

#include "geometry/homography.hpp"

namespace uno {

MsacScore score_homography(const Mat3& H, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                           double bound) {
  return msac_score([&](std::size_t i) { return homography_sampson_sq(H, x_ref[i], x_cur[i]); }, x_ref.size(), threshold_sq,
                    bound);
}

bool homography_ransac_step(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq, Prng& prng,
                            HomographyHypothesis& best) {
  Vec3 r[kHomographySampleSize], c[kHomographySampleSize];
  draw_correspondences(prng, x_ref, x_cur, r, c);
  Mat3 H;
  if (!solve_homography_4pt(r, c, H)) return false;
  const MsacScore score = score_homography(H, x_ref, x_cur, threshold_sq, best.score.cost);
  if (!(score.cost < best.score.cost)) return false;
  best.H = H;
  best.score = score;
  return true;
}

HomographyHypothesis ransac_homography(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                       const RansacParams& params, Prng& prng, double expected_inlier_ratio) {
  HomographyHypothesis best;
  const int n = static_cast<int>(x_ref.size());
  if (n < kHomographySampleSize) return best;
  int needed = adaptive_iterations(expected_inlier_ratio, kHomographySampleSize, params);
  for (int it = 0; it < needed; ++it) {
    ++best.iterations;
    if (homography_ransac_step(x_ref, x_cur, params.threshold_sq, prng, best)) {
      const double ratio = std::max(static_cast<double>(best.score.inliers) / n, expected_inlier_ratio);
      needed = adaptive_iterations(ratio, kHomographySampleSize, params);
    }
  }
  return best;
}

int classify_homography(const Mat3& H, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, double threshold_sq,
                        std::span<std::uint8_t> mask, std::span<double> err2) {
  return classify_by_error([&](std::size_t i) { return homography_sampson_sq(H, x_ref[i], x_cur[i]); }, threshold_sq,
                           mask.first(x_ref.size()), err2);
}

}  // namespace uno
