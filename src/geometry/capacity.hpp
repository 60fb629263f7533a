// Capacities of the geometric expert. Every per-call buffer is sized by
// these at configure() time, so estimate() never allocates.
#pragma once

namespace uno {

// Largest number of correspondences one estimate() call accepts.
constexpr int kMaxGeometryPoints = 2048;

// Minimal sample sizes of the two RANSAC models.
constexpr int kFivePointSampleSize = 5;
constexpr int kHomographySampleSize = 4;

// The five-point problem has at most 10 complex solutions (Nister 2004).
constexpr int kFivePointMaxSolutions = 10;

}  // namespace uno
