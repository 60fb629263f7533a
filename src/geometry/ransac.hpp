// Pieces shared by the RANSAC loops: sampling without replacement from the
// portable PRNG, the adaptive iteration bound, and MSAC scoring.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/det_math.hpp"
#include "core/prng.hpp"
#include "uno/se3.hpp"

namespace uno {

struct RansacParams {
  double threshold_sq = 0;  // squared inlier threshold on the model's error
  int max_iterations = 500;
  int min_iterations = 8;  // a few extra draws are cheap insurance against a lucky first model
  double confidence = 0.999;
};

// k distinct indices in [0, n), in draw order (n >= k, k tiny: rejection is cheapest).
template <int K>
void draw_sample(Prng& prng, int n, int (&out)[K]) {
  for (int k = 0; k < K; ++k) {
    bool repeated = true;
    while (repeated) {
      out[k] = static_cast<int>(prng.uniform(static_cast<std::uint32_t>(n)));
      repeated = std::find(out, out + k, out[k]) != out + k;
    }
  }
}

// Draws needed to see one all-inlier sample with probability `confidence`
// when a fraction `inlier_ratio` of the data are inliers.
inline int adaptive_iterations(double inlier_ratio, int sample_size, const RansacParams& params) {
  const double ratio = std::clamp(inlier_ratio, 0.0, 1.0);
  double p_good_sample = 1.0;
  for (int i = 0; i < sample_size; ++i) p_good_sample *= ratio;
  int needed = params.max_iterations;
  if (p_good_sample >= 1.0) {
    needed = 1;
  } else if (p_good_sample > 0.0) {
    const double n = det_log1p(-params.confidence) / det_log1p(-p_good_sample);
    if (n < static_cast<double>(params.max_iterations)) needed = static_cast<int>(std::ceil(n));
  }
  return std::clamp(needed, std::min(params.min_iterations, params.max_iterations), params.max_iterations);
}

// MSAC (Torr & Zisserman 2000): inliers cost their error, outliers the
// threshold. Scores the fit quality, not just the count.
struct MsacScore {
  double cost = 0;
  int inliers = 0;
};

// MSAC cost of a model whose squared error on correspondence i is
// error_sq(i); gives up (returns cost >= bound) as soon as the running cost
// reaches bound, which is what makes scoring losers cheap.
template <typename ErrorSq>
MsacScore msac_score(ErrorSq&& error_sq, std::size_t n, double threshold_sq, double bound) {
  MsacScore s;
  for (std::size_t i = 0; i < n && s.cost < bound; ++i) {
    const double e2 = error_sq(i);
    if (e2 < threshold_sq) {
      s.cost += e2;
      ++s.inliers;
    } else {
      s.cost += threshold_sq;
    }
  }
  return s;
}

// Inlier mask (and optionally each squared error) of a model; returns the count.
template <typename ErrorSq>
int classify_by_error(ErrorSq&& error_sq, double threshold_sq, std::span<std::uint8_t> mask, std::span<double> err2) {
  int inliers = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    const double e2 = error_sq(i);
    if (!err2.empty()) err2[i] = e2;
    mask[i] = e2 < threshold_sq ? 1 : 0;
    inliers += mask[i];
  }
  return inliers;
}

// Draws K distinct correspondences and copies both sides out for a minimal solver.
template <int K>
void draw_correspondences(Prng& prng, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, Vec3 (&r)[K],
                          Vec3 (&c)[K]) {
  int sample[K];
  draw_sample(prng, static_cast<int>(x_ref.size()), sample);
  for (int k = 0; k < K; ++k) {
    r[k] = x_ref[sample[k]];
    c[k] = x_cur[sample[k]];
  }
}

}  // namespace uno
