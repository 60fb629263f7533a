// SSIM (Wang et al. 2004) of two image windows, the structural half of the
// photometric error that UNO trains with and its back-end minimises
// (../shared/design/UNO.md, sections 5-6). One definition for both: the
// window BA calls it on a point's residual pattern, the training tool's torch
// version is tested against it (tests/loss).
//
// Intensities are in [0, 1] (u8 / 255), so the stabilising constants are
// the paper's (0.01)^2 and (0.03)^2 without a dynamic-range factor. The
// statistics are the windows' plain (unweighted) means, variances and
// covariance: the 3x3 box filter of the self-supervised depth literature,
// not the 11x11 Gaussian of the original SSIM, because a residual pattern
// of a few pixels has no room for a Gaussian.
#pragma once

#include <cstddef>
#include <span>

namespace uno::loss {

inline constexpr double kSsimC1 = 0.01 * 0.01;
inline constexpr double kSsimC2 = 0.03 * 0.03;

// First and second moments of a pair of windows, accumulated in T.
template <typename T>
struct WindowMoments {
  T mean_x = 0;
  T mean_y = 0;
  T var_x = 0;
  T var_y = 0;
  T cov_xy = 0;
};

// x and y are the same pixels of the two images, in the same order; both
// non-empty and of equal size (checked by the caller: this runs per point).
template <typename T>
WindowMoments<T> window_moments(std::span<const T> x, std::span<const T> y) {
  const T n = static_cast<T>(x.size());
  WindowMoments<T> m;
  for (std::size_t i = 0; i < x.size(); ++i) {
    m.mean_x += x[i];
    m.mean_y += y[i];
  }
  m.mean_x /= n;
  m.mean_y /= n;
  // Centred sums rather than E[x^2] - E[x]^2: in float the difference of
  // two nearly equal terms loses the variance of a flat window entirely.
  for (std::size_t i = 0; i < x.size(); ++i) {
    const T dx = x[i] - m.mean_x;
    const T dy = y[i] - m.mean_y;
    m.var_x += dx * dx;
    m.var_y += dy * dy;
    m.cov_xy += dx * dy;
  }
  m.var_x /= n;
  m.var_y /= n;
  m.cov_xy /= n;
  return m;
}

template <typename T>
T ssim_from_moments(const WindowMoments<T>& m) {
  const T c1 = static_cast<T>(kSsimC1);
  const T c2 = static_cast<T>(kSsimC2);
  const T numerator = (2 * m.mean_x * m.mean_y + c1) * (2 * m.cov_xy + c2);
  const T denominator = (m.mean_x * m.mean_x + m.mean_y * m.mean_y + c1) * (m.var_x + m.var_y + c2);
  return numerator / denominator;
}

// SSIM in [-1, 1]; 1 for identical windows.
template <typename T>
T window_ssim(std::span<const T> x, std::span<const T> y) {
  return ssim_from_moments(window_moments(x, y));
}

}  // namespace uno::loss
