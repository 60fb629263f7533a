// Synthetic test images for the front-end tests, rendered analytically so
// that a shifted image is exact (no resampling of the reference).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "core/det_math.hpp"
#include "core/prng.hpp"
#include "uno/image.hpp"

namespace uno::test {

// A smooth, 2-D textured function: a sum of sinusoids in random directions
// with wavelengths spread log-uniformly over 6-160 px, so that every
// pyramid level sees texture (like the 1/f spectrum of real images).
// The sum has a standard deviation of 10 * sqrt(8) = 28 grey levels around
// 128 (render() clamps the rare excursions beyond [0, 255]). Amplitude sets
// the gradients and hence the accuracy bound: with u8 rounding noise
// (sigma^2 = 1/12 per image) a 15x15 KLT patch here has a Cramer-Rao
// error of ~0.01 px.
class SmoothTexture {
 public:
  explicit SmoothTexture(std::uint64_t seed) {
    Prng prng(seed);
    for (Wave& w : waves_) {
      const double wavelength_px = kMinWavelengthPx * det_exp(prng.uniform01() * det_log(kMaxWavelengthPx / kMinWavelengthPx));
      const double angle = 2.0 * M_PI * prng.uniform01();
      const double k = 2.0 * M_PI / wavelength_px;
      double sin_angle, cos_angle;
      det_sincos(angle, &sin_angle, &cos_angle);
      w = Wave{k * cos_angle, k * sin_angle, 2.0 * M_PI * prng.uniform01()};
    }
  }
  double operator()(double x, double y) const {
    double v = 0.0;
    for (const Wave& w : waves_) v += det_sin(w.kx * x + w.ky * y + w.phase);  // the same images on every platform
    return 128.0 + kAmplitude * v;
  }
  // Image with pixel (x, y) = f(x - shift_x, y - shift_y) + offset: the
  // content moves by +shift.
  Image render(int width, int height, double shift_x = 0.0, double shift_y = 0.0, double offset = 0.0) const {
    Image image(width, height);
    for (int y = 0; y < height; ++y) {
      for (int x = 0; x < width; ++x) {
        const double v = (*this)(x - shift_x, y - shift_y) + offset;
        image.at(x, y) = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
      }
    }
    return image;
  }

 private:
  struct Wave {
    double kx, ky, phase;
  };
  static constexpr int kWaves = 16;
  static constexpr double kAmplitude = 10.0;
  static constexpr double kMinWavelengthPx = 6.0;
  static constexpr double kMaxWavelengthPx = 160.0;
  std::array<Wave, kWaves> waves_{};
};

// Checkerboard of square_px squares, dark 40 / bright 200, whose square
// edges are at x, y = origin_px + k * square_px (between pixel origin-1 and
// origin: the vertex lies at origin_px - 0.5 + k * square_px).
inline Image checkerboard(int width, int height, int square_px, int origin_px) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int cx = (x - origin_px + 1000 * square_px) / square_px;
      const int cy = (y - origin_px + 1000 * square_px) / square_px;
      image.at(x, y) = ((cx + cy) % 2 == 0) ? 40 : 200;
    }
  }
  return image;
}

inline Image constant_image(int width, int height, std::uint8_t value) {
  Image image(width, height);
  std::fill(image.data(), image.data() + width * height, value);
  return image;
}

// Fills [x0, x1) x [y0, y1) with value.
inline void fill_rect(Image& image, int x0, int y0, int x1, int y1, std::uint8_t value) {
  for (int y = y0; y < y1; ++y) std::fill(image.row(y) + x0, image.row(y) + x1, value);
}

}  // namespace uno::test
