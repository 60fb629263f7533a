// The geometric expert's configuration and its fit stage: the essential
// and homography RANSACs on the loaded correspondences, each refined.
#include <algorithm>
#include <cmath>
#include <string>

#include "core/prng.hpp"
#include "geometry/cheirality.hpp"
#include "geometry/essential_ransac.hpp"
#include "geometry/essential_refinement.hpp"
#include "geometry/geometric_expert.hpp"
#include "geometry/homography.hpp"
#include "geometry/homography_ransac.hpp"
#include "geometry/homography_refinement.hpp"

namespace uno {
namespace {

// Independent PRNG streams for the two RANSACs, derived from the caller's seed.
constexpr std::uint64_t kEssentialStream = 0xE55E;
constexpr std::uint64_t kHomographyStream = 0x4030;

constexpr int kMinRansacIterations = 8;
// Refinement alternates with re-classification (kRefineGate: see the header).
constexpr int kRefineRounds = 3;

}  // namespace

Status GeometricExpert::configure(int max_points, const RelativePoseParams& params) {
  if (max_points < 1 || max_points > kMaxGeometryPoints) {
    return usage_error("geometric expert: max_points " + std::to_string(max_points) + " outside [1, " +
                       std::to_string(kMaxGeometryPoints) + "]");
  }
  if (!(params.inlier_threshold_norm > 0) || !std::isfinite(params.inlier_threshold_norm)) {
    return usage_error("geometric expert: inlier_threshold_norm must be positive and finite");
  }
  if (params.max_iterations < 1) return usage_error("geometric expert: max_iterations must be >= 1");
  if (!(params.confidence > 0 && params.confidence < 1)) {
    return usage_error("geometric expert: confidence must be in (0, 1)");
  }
  if (params.min_inliers < kFivePointSampleSize) {
    return usage_error("geometric expert: min_inliers must be >= " + std::to_string(kFivePointSampleSize));
  }
  if (!(params.min_parallax_deg >= 0) || !std::isfinite(params.min_parallax_deg)) {
    return usage_error("geometric expert: min_parallax_deg must be >= 0");
  }
  if (!(params.min_inlier_ratio >= 0 && params.min_inlier_ratio <= 1)) {
    return usage_error("geometric expert: min_inlier_ratio must be in [0, 1]");
  }
  if (params.refine_iterations < 0) return usage_error("geometric expert: refine_iterations must be >= 0");

  params_ = params;
  capacity_ = max_points;
  const auto n = static_cast<std::size_t>(max_points);
  x_ref_.assign(n, Vec3::Zero());
  x_cur_.assign(n, Vec3::Zero());
  mask_e_.assign(n, 0);
  mask_h_.assign(n, 0);
  mask_union_.assign(n, 0);
  err2_e_.assign(n, 0.0);
  err2_h_.assign(n, 0.0);
  err2_r_.assign(n, 0.0);
  scratch_.assign(n, 0.0);
  return ok_status();
}

Status GeometricExpert::configure(const ExpertConfig& config) {
  RelativePoseParams params;
  params.inlier_threshold_norm = config.inlier_threshold_norm;
  params.min_inliers = config.min_inliers;
  params.min_parallax_deg = config.min_parallax_deg;
  return configure(config.max_points, params);
}

bool GeometricExpert::load(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur) {
  for (std::size_t i = 0; i < xy_ref.size(); ++i) {
    if (!xy_ref[i].allFinite() || !xy_cur[i].allFinite()) return false;
    x_ref_[i] = Vec3(xy_ref[i].x(), xy_ref[i].y(), 1.0);
    x_cur_[i] = Vec3(xy_cur[i].x(), xy_cur[i].y(), 1.0);
  }
  return true;
}

RansacParams GeometricExpert::ransac_params(double threshold_sq) const {
  RansacParams ransac;
  ransac.max_iterations = params_.max_iterations;
  ransac.min_iterations = std::min(kMinRansacIterations, params_.max_iterations);
  ransac.confidence = params_.confidence;
  ransac.threshold_sq = threshold_sq;
  return ransac;
}

void GeometricExpert::fit_essential(int n, std::uint64_t seed, Fits* fits) {
  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  const std::span<std::uint8_t> mask_e(mask_e_.data(), n);
  const double thr2_e = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  LmOptions lm;
  lm.max_iterations = params_.refine_iterations;
  Prng prng_e(Prng::mix(seed, kEssentialStream));
  constexpr double gate2 = kRefineGate * kRefineGate;
  LocalOptimization lo;
  lo.scratch_mask = std::span<std::uint8_t>(mask_union_.data(), n);
  lo.gate_threshold_sq = thr2_e * gate2;
  lo.cauchy_scale = params_.inlier_threshold_norm;
  const EssentialHypothesis eh = ransac_essential(xr, xc, ransac_params(thr2_e), prng_e, &lo);
  if (!eh.valid()) {
    std::fill(mask_e.begin(), mask_e.end(), 0);
    return;
  }
  classify_essential(eh.E, xr, xc, thr2_e, mask_e);
  fits->e_pose = choose_essential_pose(eh.E, xr, xc, mask_e).pose;
  for (int round = 0; round < kRefineRounds; ++round) {
    const Mat3 E = essential_from_pose(fits->e_pose.R_cur_ref, fits->e_pose.t_cur_ref);
    classify_essential(E, xr, xc, thr2_e * gate2, mask_e);
    keep_in_front(fits->e_pose, xr, xc, mask_e);
    refine_essential_pose(xr, xc, mask_e, fits->e_pose, lm, params_.inlier_threshold_norm);
  }
  const Mat3 E = essential_from_pose(fits->e_pose.R_cur_ref, fits->e_pose.t_cur_ref);
  fits->e_inliers = classify_essential(E, xr, xc, thr2_e, mask_e, std::span<double>(err2_e_.data(), n));
}

void GeometricExpert::fit_homography(int n, std::uint64_t seed, Fits* fits) {
  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  const std::span<std::uint8_t> mask_h(mask_h_.data(), n);
  const double thr2_e = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  const double thr2_h = thr2_e * (kChi2Dof2 / kChi2Dof1);
  LmOptions lm;
  lm.max_iterations = params_.refine_iterations;
  Prng prng_h(Prng::mix(seed, kHomographyStream));
  constexpr double gate2 = kRefineGate * kRefineGate;
  // Were the scene planar, the plane would carry (nearly) all of E's inliers.
  const double expected_plane_share = kPlanarCoverage * fits->e_inliers / n;
  const HomographyHypothesis hh = ransac_homography(xr, xc, ransac_params(thr2_h), prng_h, expected_plane_share);
  if (!hh.valid()) {
    std::fill(mask_h.begin(), mask_h.end(), 0);
    return;
  }
  fits->H = hh.H;
  for (int round = 0; round < kRefineRounds; ++round) {
    classify_homography(fits->H, xr, xc, thr2_h * gate2, mask_h);
    refine_homography(xr, xc, mask_h, fits->H, lm, std::sqrt(thr2_h));
  }
  fits->h_inliers = classify_homography(fits->H, xr, xc, thr2_h, mask_h, std::span<double>(err2_h_.data(), n));
}

GeometricExpert::Fits GeometricExpert::fit_models(int n, std::uint64_t seed) {
  Fits fits;
  fit_essential(n, seed, &fits);
  fit_homography(n, seed, &fits);
  return fits;
}

}  // namespace uno
