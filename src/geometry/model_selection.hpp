// Model selection by Torr's Geometric Robust Information Criterion
// (GRIC, Torr 1998):
//   GRIC = sum_i rho(e_i^2 / sigma^2) + lambda1 d n + lambda2 k,
//   rho(x) = min(x, lambda3 (r - d)),
// r = 4 (two image points), d the model's manifold dimension, k its
// parameter count, lambda1 = ln r, lambda2 = ln(r n), lambda3 = 2. Lower is
// better. The errors are Sampson distances, which for every model here live
// in the same 4-D space (x_ref, y_ref, x_cur, y_cur), so the scores compare.
#pragma once

#include <cstdint>
#include <span>

namespace uno {

struct GricModel {
  double manifold_dim;  // d
  double params;        // k
};

constexpr GricModel kGricEssential{3.0, 5.0};
constexpr GricModel kGricHomography{2.0, 8.0};
constexpr GricModel kGricRotation{2.0, 3.0};  // a homography that is a rotation

struct GricScore {
  double score = 0;
  int points = 0;  // correspondences scored
};

// Per-coordinate noise from the residuals of a model with `codim`
// constraints (1 for E, 2 for H): their squared Sampson distances follow
// sigma^2 chi^2(codim), whose median is 0.455 (codim 1) or 1.386 (codim 2).
// GRIC needs the actual noise: a sigma guessed from the threshold misjudges
// the models' caps as soon as the tracker is noisier or cleaner than assumed.
// Returns 0 when no point is used.
double robust_sigma(std::span<const double> err2, std::span<const std::uint8_t> use, int codim,
                    std::span<double> scratch);

// Scores the points with use[i] != 0. err2 are squared Sampson distances,
// sigma the per-coordinate noise in the same units.
GricScore compute_gric(const GricModel& model, std::span<const double> err2, std::span<const std::uint8_t> use,
                       double sigma);

}  // namespace uno
