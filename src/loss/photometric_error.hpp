// The photometric error of UNO: 0.85 * (1 - SSIM) / 2 + 0.15 * L1, the
// weighting of the self-supervised depth literature (Godard et al.,
// monodepth2) that the paper adopts. SSIM catches structure under a
// brightness change that L1 alone would report as error; L1 keeps the
// gradient alive where SSIM saturates. Intensities are in [0, 1].
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>

#include "loss/ssim.hpp"

namespace uno::loss {

inline constexpr double kSsimShare = 0.85;
inline constexpr double kL1Share = 1.0 - kSsimShare;

// The dissimilarity (1 - SSIM) / 2, clamped to [0, 1] as training clamps it:
// SSIM of a pair of windows can leave [-1, 1] by rounding.
template <typename T>
T ssim_dissimilarity(T ssim) {
  return std::clamp((T(1) - ssim) / T(2), T(0), T(1));
}

template <typename T>
T photometric_error(T ssim, T l1) {
  return static_cast<T>(kSsimShare) * ssim_dissimilarity(ssim) + static_cast<T>(kL1Share) * l1;
}

// Mean absolute difference of two windows.
template <typename T>
T mean_abs_difference(std::span<const T> x, std::span<const T> y) {
  T sum = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sum += std::abs(x[i] - y[i]);
  return sum / static_cast<T>(x.size());
}

// The error of one window pair: SSIM over the window, L1 its mean. x and y
// non-empty and of equal size.
template <typename T>
T window_photometric_error(std::span<const T> x, std::span<const T> y) {
  return photometric_error(window_ssim(x, y), mean_abs_difference(x, y));
}

}  // namespace uno::loss
