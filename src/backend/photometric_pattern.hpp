// The residual pattern of a photometric point: 8 pixels around it in a
// sparse diamond (the layout DSO found to keep most of a 5x5 patch's
// information at a third of the cost). Offsets are in pixels of the level
// the residual is evaluated on, applied in the host and in the target alike
// (the patch is assumed not to rotate or scale between keyframes of one
// window; the pose Jacobian is the centre's).
#pragma once

#include <array>

namespace uno {

constexpr int kPatternPixels = 8;
// Reads reach this far around a point's centre: the pattern, one more
// pixel for the central-difference gradient and one for bilinear taps.
constexpr int kPatternReachPx = 2 + 1 + 1;

struct PatternOffset {
  int dx, dy;
};

inline constexpr std::array<PatternOffset, kPatternPixels> kPattern = {{
    {0, -2},
    {-1, -1},
    {1, -1},
    {-2, 0},
    {0, 0},
    {2, 0},
    {-1, 1},
    {0, 2},
}};

}  // namespace uno
