// Types and capacities shared by the image front-end (pyramid, corner
// detector, KLT tracker).
//
// Pixel coordinates follow the OpenCV convention: pixel centres sit at
// integer coordinates, (0, 0) is the centre of the top-left pixel. The
// binomial pyramid keeps that convention at every level, so a point at uv_px
// on level 0 is at uv_px / 2^l on level l (no half-pixel offset).
#pragma once

#include <Eigen/Core>

namespace uno {

using Vec2f = Eigen::Vector2f;

// Capacities: everything the front-end allocates is sized from these at
// configure() time, never per frame.
constexpr int kMaxPyramidLevels = 6;
constexpr int kMaxImageWidth = 2048;
constexpr int kMaxImageHeight = 1536;

}  // namespace uno
