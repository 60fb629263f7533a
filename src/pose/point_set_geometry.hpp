// Shape tests on 3-D point sets that decide whether a pose is observable.
#pragma once

#include <cstdint>
#include <span>

#include "uno/se3.hpp"

namespace uno {

// Ratio of the second to the largest principal standard deviation of a point
// set below which it is treated as a line: the rotation about that line is
// then unobservable from the projections.
constexpr double kMinLateralSpreadRatio = 1e-4;

// True when the points selected by mask (mask empty = all points) coincide
// or lie on one line.
bool points_collinear(std::span<const Vec3> points, std::span<const std::uint8_t> mask);

}  // namespace uno
