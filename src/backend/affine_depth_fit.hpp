// Robust fit of a keyframe's affine depth map, metric depth = A * d^ + B,
// from pairs (affine-invariant prior d^, triangulated metric depth) on the
// points the caller trusts (RANSAC inliers: sky and moving objects stay out).
//
// Residuals are relative, (A d^ + B - depth) / depth, because depth errors
// of triangulation and of depth networks grow with depth. The start is a
// deterministic median estimate (slope between the medians of the lower
// and upper halves in d^, then the median intercept; ~25 % breakdown), then
// Huber IRLS with a MAD scale refines it. No heap: scratch is sized by
// kMaxAffineFitPoints.
#pragma once

#include <span>

#include "backend/window_capacity.hpp"

namespace uno {

constexpr int kMaxAffineFitPoints = kMaxWindowLandmarks;
constexpr int kMinAffineFitPoints = 4;

struct AffineFitOptions {
  int max_iterations = 20;  // IRLS rounds
  double huber_k = 1.345;   // Huber threshold in robust sigmas (95 % Gaussian efficiency)
  double inlier_sigmas = 3.0;  // |relative residual| <= this * sigma counts as inlier
  // Floor of the robust sigma: exact data would otherwise give a zero
  // Huber threshold.
  double min_sigma_rel = 1e-6;
};

struct AffineDepthFit {
  bool ok = false;
  const char* reason = "";
  double affine_scale = 1.0;    // A
  double affine_shift_m = 0.0;  // B
  double sigma_rel = 0.0;       // robust (MAD) sigma of the relative residuals
  int inliers = 0;
  int iterations = 0;
};

// prior_depth and depth_m are indexed by indices (each index < both
// lengths, at most kMaxAffineFitPoints of them); depths must be > 0.
AffineDepthFit fit_affine_depth(std::span<const double> prior_depth, std::span<const double> depth_m,
                                std::span<const int> indices, const AffineFitOptions& options = {});

}  // namespace uno
