// The images of a window keyframe that the photometric term reads: u8
// pyramid levels (level l is 2^-l of level 0, pixel centres at u_l = u_0 /
// 2^l), not owned. Each level must allow reads kImageBorderPx outside its
// interior (the front-end's pyramids replicate a wider border), so a
// residual near the edge needs no clamping, and the sampling below is
// integer reads combined in double: the same bits on every machine.
#pragma once

#include <array>
#include <cmath>

#include "backend/window_capacity.hpp"
#include "uno/image_view.hpp"

namespace uno {

// Reads at most this far outside a level are valid (see above).
constexpr int kImageBorderPx = 16;

struct KeyframeImage {
  std::array<ImageView, kMaxPhotometricLevels> level{};
  int num_levels = 0;  // 0: no image, the keyframe takes no photometric part

  bool has(int l) const { return l < num_levels && !level[static_cast<std::size_t>(l)].empty(); }
};

// True when every read of a point at (u, v) reaching `reach_px` around it
// stays within the level's readable border.
inline bool readable(const ImageView& image, double u, double v, int reach_px) {
  const double lo = -(kImageBorderPx - reach_px);
  return u >= lo && v >= lo && u <= image.width - 1 - lo && v <= image.height - 1 - lo;
}

// Intensity in [0, 1] (u8 / 255) and its gradient (per pixel of the level)
// at a sub-pixel position: bilinear interpolation of the pixels and of
// their central differences (the gradient is then continuous, which keeps
// Gauss-Newton smooth across pixel boundaries). The caller checked
// readable(.., 2).
struct IntensitySample {
  double value = 0.0;
  double du = 0.0;
  double dv = 0.0;
};

inline IntensitySample sample_intensity(const ImageView& image, double u, double v) {
  const double fu = std::floor(u), fv = std::floor(v);
  const int x = static_cast<int>(fu), y = static_cast<int>(fv);
  const double ax = u - fu, ay = v - fv;
  // The 4x4 neighbourhood rows y-1 .. y+2, columns x-1 .. x+2.
  double p[4][4];
  for (int j = 0; j < 4; ++j) {
    const std::uint8_t* row = image.row(y - 1 + j) + (x - 1);
    for (int i = 0; i < 4; ++i) p[j][i] = row[i];
  }
  const double w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay), w01 = (1 - ax) * ay, w11 = ax * ay;
  auto bilinear = [&](auto f) { return w00 * f(1, 1) + w10 * f(2, 1) + w01 * f(1, 2) + w11 * f(2, 2); };
  constexpr double kScale = 1.0 / 255.0;
  IntensitySample s;
  s.value = kScale * bilinear([&](int i, int j) { return p[j][i]; });
  s.du = 0.5 * kScale * bilinear([&](int i, int j) { return p[j][i + 1] - p[j][i - 1]; });
  s.dv = 0.5 * kScale * bilinear([&](int i, int j) { return p[j + 1][i] - p[j - 1][i]; });
  return s;
}

// The intensity alone (the cost's inner loop): the same value as
// sample_intensity's, from the 2x2 pixels it interpolates.
inline double sample_value(const ImageView& image, double u, double v) {
  const double fu = std::floor(u), fv = std::floor(v);
  const int x = static_cast<int>(fu), y = static_cast<int>(fv);
  const double ax = u - fu, ay = v - fv;
  const std::uint8_t* r0 = image.row(y) + x;
  const std::uint8_t* r1 = image.row(y + 1) + x;
  const double w00 = (1 - ax) * (1 - ay), w10 = ax * (1 - ay), w01 = (1 - ax) * ay, w11 = ax * ay;
  return (1.0 / 255.0) * (w00 * r0[0] + w10 * r0[1] + w01 * r1[0] + w11 * r1[1]);
}

}  // namespace uno
