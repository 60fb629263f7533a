// Per-pixel photometric error of two whole images on 3x3 windows with
// reflected borders: the form the training tool's loss takes (a 3x3 box
// filter over a reflection-padded image, as monodepth2's SSIM), written
// once here so that the torch version can be tested against it pixel for
// pixel (tests/loss). The back-end uses the window form
// (photometric_error.hpp) on its residual patterns instead.
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "loss/photometric_error.hpp"

namespace uno::loss {

// A row-major float image, intensities in [0, 1]; not owned.
struct FloatImageView {
  const float* pixels = nullptr;
  int width = 0;
  int height = 0;
  int stride = 0;  // floats per row, >= width

  float at(int x, int y) const { return pixels[static_cast<std::ptrdiff_t>(y) * stride + x]; }
};

// Reflection about the border pixel (-1 -> 1, n -> n - 2), as
// torch.nn.ReflectionPad2d(1). n >= 2.
inline int reflect_index(int i, int n) {
  if (i < 0) return -i;
  if (i >= n) return 2 * (n - 1) - i;
  return i;
}

inline constexpr int kMapWindow = 3;
inline constexpr int kMapWindowPixels = kMapWindow * kMapWindow;

// The 3x3 window around (x, y) of `image`, borders reflected.
inline std::array<float, kMapWindowPixels> window_3x3(const FloatImageView& image, int x, int y) {
  std::array<float, kMapWindowPixels> w{};
  int k = 0;
  for (int dy = -1; dy <= 1; ++dy) {
    for (int dx = -1; dx <= 1; ++dx) {
      w[k++] = image.at(reflect_index(x + dx, image.width), reflect_index(y + dy, image.height));
    }
  }
  return w;
}

// out[y * width + x] = 0.85 * (1 - SSIM_3x3) / 2 + 0.15 * |a - b| at (x, y):
// the L1 term is the pixel's own difference, not the window's mean, as in
// training. a and b have the same size, each side >= 2; out holds
// width * height values.
inline void photometric_error_map(const FloatImageView& a, const FloatImageView& b, std::span<float> out) {
  for (int y = 0; y < a.height; ++y) {
    for (int x = 0; x < a.width; ++x) {
      const auto wa = window_3x3(a, x, y);
      const auto wb = window_3x3(b, x, y);
      const float ssim = window_ssim<float>(wa, wb);
      const float l1 = std::abs(a.at(x, y) - b.at(x, y));
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x)] =
          photometric_error(ssim, l1);
    }
  }
}

}  // namespace uno::loss
