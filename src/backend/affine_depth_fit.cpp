#include "backend/affine_depth_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/median.hpp"

namespace uno {

namespace {

constexpr double kMadToSigma = 1.4826;  // MAD of a unit Gaussian is 1 / 1.4826

// Median of v[0, n) (reorders v). n > 0.
double median(std::span<double> v, int n) { return median_in_place(v.first(static_cast<std::size_t>(n))); }

// The selected (prior, depth) pairs, and scratch for the medians.
struct Samples {
  std::array<double, kMaxAffineFitPoints> x{}, y{}, scratch{};
  int n = 0;
};

// Copies the indexed pairs into *samples: "" or why they cannot be fitted.
const char* gather(std::span<const double> prior_depth, std::span<const double> depth_m, std::span<const int> indices,
                   Samples* samples) {
  const int n = static_cast<int>(indices.size());
  if (n < kMinAffineFitPoints) return "affine depth fit: too few points";
  if (n > kMaxAffineFitPoints) return "affine depth fit: more points than kMaxAffineFitPoints";
  samples->n = n;
  for (int i = 0; i < n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    const int idx = indices[s];
    const std::size_t at = static_cast<std::size_t>(idx);
    if (idx < 0 || at >= prior_depth.size() || at >= depth_m.size()) return "affine depth fit: index out of range";
    samples->x[s] = prior_depth[at];
    samples->y[s] = depth_m[at];
    if (!(samples->y[s] > 0.0) || !std::isfinite(samples->x[s])) {
      return "affine depth fit: depths must be finite and > 0";
    }
  }
  return "";
}

// Start: split at the median prior, slope between the halves' medians, then
// the median intercept. "" or why there is no line.
const char* initial_line(Samples& v, double* A, double* B) {
  const int n = v.n;
  std::copy(v.x.begin(), v.x.begin() + n, v.scratch.begin());
  const double x_split = median(v.scratch, n);
  std::array<double, kMaxAffineFitPoints> lo_x{}, lo_y{}, hi_x{}, hi_y{};
  int n_lo = 0, n_hi = 0;
  for (int i = 0; i < n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    if (v.x[s] < x_split) {
      lo_x[static_cast<std::size_t>(n_lo)] = v.x[s];
      lo_y[static_cast<std::size_t>(n_lo++)] = v.y[s];
    } else {
      hi_x[static_cast<std::size_t>(n_hi)] = v.x[s];
      hi_y[static_cast<std::size_t>(n_hi++)] = v.y[s];
    }
  }
  if (n_lo == 0 || n_hi == 0) return "affine depth fit: priors do not vary";
  const double dx = median(hi_x, n_hi) - median(lo_x, n_lo);
  if (!(dx > 0.0)) return "affine depth fit: priors do not vary";
  *A = (median(hi_y, n_hi) - median(lo_y, n_lo)) / dx;
  for (int i = 0; i < n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    v.scratch[s] = v.y[s] - *A * v.x[s];
  }
  *B = median(v.scratch, n);
  return "";
}

double robust_sigma(Samples& v, double a, double b, const AffineFitOptions& options) {
  for (int i = 0; i < v.n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    v.scratch[s] = std::abs((a * v.x[s] + b - v.y[s]) / v.y[s]);
  }
  return std::max(kMadToSigma * median(v.scratch, v.n), options.min_sigma_rel);
}

// Huber IRLS on the relative residuals: weighted least squares in (A, B)
// with weights w_i / y_i^2, solved in closed form (2x2). "" or why not.
// Own loop, not minimize_lm: IRLS re-estimates the scale each pass and has no cost test or damping.
const char* irls(Samples& v, const AffineFitOptions& options, double* A, double* B, double* sigma, int* iterations) {
  *sigma = robust_sigma(v, *A, *B, options);
  for (int it = 0; it < options.max_iterations; ++it) {
    const double threshold = options.huber_k * *sigma;
    double s_w = 0, s_wx = 0, s_wxx = 0, s_wy = 0, s_wxy = 0;
    for (int i = 0; i < v.n; ++i) {
      const std::size_t s = static_cast<std::size_t>(i);
      const double r = std::abs((*A * v.x[s] + *B - v.y[s]) / v.y[s]);
      const double w = (r <= threshold ? 1.0 : threshold / r) / (v.y[s] * v.y[s]);
      s_w += w;
      s_wx += w * v.x[s];
      s_wxx += w * v.x[s] * v.x[s];
      s_wy += w * v.y[s];
      s_wxy += w * v.x[s] * v.y[s];
    }
    const double det = s_w * s_wxx - s_wx * s_wx;
    if (!(det > 0.0)) return "affine depth fit: degenerate weighted system";
    const double A_new = (s_w * s_wxy - s_wx * s_wy) / det;
    const double B_new = (s_wxx * s_wy - s_wx * s_wxy) / det;
    const double change = std::abs(A_new - *A) + std::abs(B_new - *B);
    *A = A_new;
    *B = B_new;
    *sigma = robust_sigma(v, *A, *B, options);
    *iterations = it + 1;
    if (change <= 1e-12 * (std::abs(*A) + std::abs(*B))) break;
  }
  return "";
}

}  // namespace

AffineDepthFit fit_affine_depth(std::span<const double> prior_depth, std::span<const double> depth_m,
                                std::span<const int> indices, const AffineFitOptions& options) {
  AffineDepthFit fit;
  Samples samples;
  double A = 0.0, B = 0.0, sigma = 0.0;
  fit.reason = gather(prior_depth, depth_m, indices, &samples);
  if (*fit.reason == '\0') fit.reason = initial_line(samples, &A, &B);
  if (*fit.reason == '\0') fit.reason = irls(samples, options, &A, &B, &sigma, &fit.iterations);
  if (*fit.reason != '\0') return fit;

  fit.ok = true;
  fit.affine_scale = A;
  fit.affine_shift_m = B;
  fit.sigma_rel = sigma;
  for (int i = 0; i < samples.n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    fit.inliers += std::abs((A * samples.x[s] + B - samples.y[s]) / samples.y[s]) <= options.inlier_sigmas * sigma;
  }
  return fit;
}

}  // namespace uno
