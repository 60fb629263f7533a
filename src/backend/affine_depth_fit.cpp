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

}  // namespace

AffineDepthFit fit_affine_depth(std::span<const double> prior_depth, std::span<const double> depth_m,
                                std::span<const int> indices, const AffineFitOptions& options) {
  AffineDepthFit fit;
  const int n = static_cast<int>(indices.size());
  if (n < kMinAffineFitPoints) return fit.reason = "affine depth fit: too few points", fit;
  if (n > kMaxAffineFitPoints) return fit.reason = "affine depth fit: more points than kMaxAffineFitPoints", fit;
  std::array<double, kMaxAffineFitPoints> x{}, y{}, scratch{};
  for (int i = 0; i < n; ++i) {
    const int idx = indices[static_cast<std::size_t>(i)];
    if (idx < 0 || static_cast<std::size_t>(idx) >= prior_depth.size() || static_cast<std::size_t>(idx) >= depth_m.size())
      return fit.reason = "affine depth fit: index out of range", fit;
    x[static_cast<std::size_t>(i)] = prior_depth[static_cast<std::size_t>(idx)];
    y[static_cast<std::size_t>(i)] = depth_m[static_cast<std::size_t>(idx)];
    if (!(y[static_cast<std::size_t>(i)] > 0.0) || !std::isfinite(x[static_cast<std::size_t>(i)]))
      return fit.reason = "affine depth fit: depths must be finite and > 0", fit;
  }

  // Start: split at the median prior, slope between the halves' medians.
  std::copy(x.begin(), x.begin() + n, scratch.begin());
  const double x_split = median(scratch, n);
  double A = 0.0, B = 0.0;
  {
    std::array<double, kMaxAffineFitPoints> lo_x{}, lo_y{}, hi_x{}, hi_y{};
    int n_lo = 0, n_hi = 0;
    for (int i = 0; i < n; ++i) {
      if (x[static_cast<std::size_t>(i)] < x_split) {
        lo_x[static_cast<std::size_t>(n_lo)] = x[static_cast<std::size_t>(i)];
        lo_y[static_cast<std::size_t>(n_lo++)] = y[static_cast<std::size_t>(i)];
      } else {
        hi_x[static_cast<std::size_t>(n_hi)] = x[static_cast<std::size_t>(i)];
        hi_y[static_cast<std::size_t>(n_hi++)] = y[static_cast<std::size_t>(i)];
      }
    }
    if (n_lo == 0 || n_hi == 0) return fit.reason = "affine depth fit: priors do not vary", fit;
    const double dx = median(hi_x, n_hi) - median(lo_x, n_lo);
    if (!(dx > 0.0)) return fit.reason = "affine depth fit: priors do not vary", fit;
    A = (median(hi_y, n_hi) - median(lo_y, n_lo)) / dx;
    for (int i = 0; i < n; ++i) scratch[static_cast<std::size_t>(i)] = y[static_cast<std::size_t>(i)] - A * x[static_cast<std::size_t>(i)];
    B = median(scratch, n);
  }

  auto robust_sigma = [&](double a, double b) {
    for (int i = 0; i < n; ++i) {
      const std::size_t s = static_cast<std::size_t>(i);
      scratch[s] = std::abs((a * x[s] + b - y[s]) / y[s]);
    }
    return std::max(kMadToSigma * median(scratch, n), options.min_sigma_rel);
  };

  // Huber IRLS on the relative residuals: weighted least squares in (A, B)
  // with weights w_i / y_i^2, solved in closed form (2x2).
  double sigma = robust_sigma(A, B);
  for (int it = 0; it < options.max_iterations; ++it) {
    const double threshold = options.huber_k * sigma;
    double s_w = 0, s_wx = 0, s_wxx = 0, s_wy = 0, s_wxy = 0;
    for (int i = 0; i < n; ++i) {
      const std::size_t s = static_cast<std::size_t>(i);
      const double r = std::abs((A * x[s] + B - y[s]) / y[s]);
      const double w = (r <= threshold ? 1.0 : threshold / r) / (y[s] * y[s]);
      s_w += w;
      s_wx += w * x[s];
      s_wxx += w * x[s] * x[s];
      s_wy += w * y[s];
      s_wxy += w * x[s] * y[s];
    }
    const double det = s_w * s_wxx - s_wx * s_wx;
    if (!(det > 0.0)) return fit.reason = "affine depth fit: degenerate weighted system", fit;
    const double A_new = (s_w * s_wxy - s_wx * s_wy) / det;
    const double B_new = (s_wxx * s_wy - s_wx * s_wxy) / det;
    const double change = std::abs(A_new - A) + std::abs(B_new - B);
    A = A_new;
    B = B_new;
    sigma = robust_sigma(A, B);
    fit.iterations = it + 1;
    if (change <= 1e-12 * (std::abs(A) + std::abs(B))) break;
  }

  fit.ok = true;
  fit.affine_scale = A;
  fit.affine_shift_m = B;
  fit.sigma_rel = sigma;
  for (int i = 0; i < n; ++i) {
    const std::size_t s = static_cast<std::size_t>(i);
    fit.inliers += std::abs((A * x[s] + B - y[s]) / y[s]) <= options.inlier_sigmas * sigma;
  }
  return fit;
}

}  // namespace uno
