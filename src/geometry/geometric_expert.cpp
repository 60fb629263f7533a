#include "geometry/geometric_expert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "core/median.hpp"
#include "core/prng.hpp"
#include "geometry/cheirality.hpp"
#include "geometry/essential_ransac.hpp"
#include "geometry/essential_refinement.hpp"
#include "geometry/homography.hpp"
#include "geometry/homography_ransac.hpp"
#include "geometry/homography_refinement.hpp"
#include "geometry/model_selection.hpp"
#include "geometry/planar_pose.hpp"
#include "geometry/rotation_fit.hpp"
#include "geometry/triangulation.hpp"
#include "core/det_math.hpp"

namespace uno {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// 95 % quantiles of chi^2 with 1 and 2 degrees of freedom: the essential
// Sampson error has one, the homography's two. The threshold is read as the
// essential one; sigma follows from it.
constexpr double kChi2Dof1 = 3.841;
constexpr double kChi2Dof2 = 5.991;

// Independent PRNG streams for the two RANSACs, derived from the caller's seed.
constexpr std::uint64_t kEssentialStream = 0xE55E;
constexpr std::uint64_t kHomographyStream = 0x4030;

constexpr int kMinRansacIterations = 8;
// Refinement alternates with re-classification. It runs on the points
// within kRefineGate thresholds (and in front of both cameras), under a
// Cauchy loss of one threshold: a hard 1-threshold set chosen around the
// RANSAC model would keep confirming that model's bias, and outliers that
// happen to sit near it would pull further.
constexpr int kRefineRounds = 3;
constexpr double kRefineGate = 2.0;

// The noise estimate for GRIC stays within this factor of the one implied
// by the threshold (a handful of residuals must not swing it arbitrarily).
constexpr double kSigmaRange = 4.0;
// H inliers >= this share of E inliers: treat the scene as planar.
constexpr double kPlanarCoverage = 0.9;
// Two ambiguous plane decompositions whose rotations agree this closely
// still give a usable rotation-only answer.
constexpr double kRotationAgreementDeg = 0.1;

// Confidence shaping (see RelativePose::confidence).
constexpr double kFullTrustParallaxMultiple = 3.0;
constexpr double kGricMarginForFullTrust = 1.0;  // GRIC units per scored point

}  // namespace

const char* to_string(RelativePoseModel model) {
  switch (model) {
    case RelativePoseModel::kEssential:
      return "essential";
    case RelativePoseModel::kHomography:
      return "homography";
    case RelativePoseModel::kRotationOnly:
      return "rotation-only";
    case RelativePoseModel::kFailed:
      return "failed";
  }
  return "unknown";
}

struct GeometricExpert::Fits {
  PoseCandidate e_pose;
  int e_inliers = 0;
  Mat3 H = Mat3::Identity();
  int h_inliers = 0;
};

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

bool GeometricExpert::load(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur) {
  for (std::size_t i = 0; i < xy_ref.size(); ++i) {
    if (!xy_ref[i].allFinite() || !xy_cur[i].allFinite()) return false;
    x_ref_[i] = Vec3(xy_ref[i].x(), xy_ref[i].y(), 1.0);
    x_cur_[i] = Vec3(xy_cur[i].x(), xy_cur[i].y(), 1.0);
  }
  return true;
}

GeometricExpert::Fits GeometricExpert::fit_models(int n, std::uint64_t seed) {
  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  const std::span<std::uint8_t> mask_e(mask_e_.data(), n);
  const std::span<std::uint8_t> mask_h(mask_h_.data(), n);
  const std::span<double> err2_e(err2_e_.data(), n);
  const std::span<double> err2_h(err2_h_.data(), n);
  const double thr2_e = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  const double thr2_h = thr2_e * (kChi2Dof2 / kChi2Dof1);
  LmOptions lm;
  lm.max_iterations = params_.refine_iterations;

  RansacParams ransac;
  ransac.max_iterations = params_.max_iterations;
  ransac.min_iterations = std::min(kMinRansacIterations, params_.max_iterations);
  ransac.confidence = params_.confidence;
  Fits fits;

  ransac.threshold_sq = thr2_e;
  Prng prng_e(Prng::mix(seed, kEssentialStream));
  constexpr double gate2 = kRefineGate * kRefineGate;
  LocalOptimization lo;
  lo.scratch_mask = std::span<std::uint8_t>(mask_union_.data(), n);
  lo.gate_threshold_sq = thr2_e * gate2;
  lo.cauchy_scale = params_.inlier_threshold_norm;
  const EssentialHypothesis eh = ransac_essential(xr, xc, ransac, prng_e, &lo);
  if (eh.valid()) {
    classify_essential(eh.E, xr, xc, thr2_e, mask_e);
    fits.e_pose = choose_essential_pose(eh.E, xr, xc, mask_e).pose;
    for (int round = 0; round < kRefineRounds; ++round) {
      const Mat3 E = essential_from_pose(fits.e_pose.R_cur_ref, fits.e_pose.t_cur_ref);
      classify_essential(E, xr, xc, thr2_e * gate2, mask_e);
      keep_in_front(fits.e_pose, xr, xc, mask_e);
      refine_essential_pose(xr, xc, mask_e, fits.e_pose, lm, params_.inlier_threshold_norm);
    }
    const Mat3 E = essential_from_pose(fits.e_pose.R_cur_ref, fits.e_pose.t_cur_ref);
    fits.e_inliers = classify_essential(E, xr, xc, thr2_e, mask_e, err2_e);
  } else {
    std::fill(mask_e.begin(), mask_e.end(), 0);
  }

  ransac.threshold_sq = thr2_h;
  Prng prng_h(Prng::mix(seed, kHomographyStream));
  // Were the scene planar, the plane would carry (nearly) all of E's inliers.
  const double expected_plane_share = kPlanarCoverage * fits.e_inliers / n;
  const HomographyHypothesis hh = ransac_homography(xr, xc, ransac, prng_h, expected_plane_share);
  if (hh.valid()) {
    fits.H = hh.H;
    for (int round = 0; round < kRefineRounds; ++round) {
      classify_homography(fits.H, xr, xc, thr2_h * gate2, mask_h);
      refine_homography(xr, xc, mask_h, fits.H, lm, std::sqrt(thr2_h));
    }
    fits.h_inliers = classify_homography(fits.H, xr, xc, thr2_h, mask_h, err2_h);
  } else {
    std::fill(mask_h.begin(), mask_h.end(), 0);
  }
  return fits;
}

double GeometricExpert::median_parallax_deg(const Mat3& R_cur_ref, std::span<const std::uint8_t> mask) {
  int count = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] != 0) scratch_[count++] = ray_angle_rad(R_cur_ref, x_ref_[i], x_cur_[i]);
  }
  if (count == 0) return 0;
  return upper_median_in_place(std::span<double>(scratch_.data(), static_cast<std::size_t>(count))) * kRadToDeg;
}

const char* GeometricExpert::format_reason(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(reason_, kReasonCapacity, format, args);
  va_end(args);
  return reason_;
}

RelativePose GeometricExpert::failed(const char* reason) {
  RelativePose out;
  out.model = RelativePoseModel::kFailed;
  out.reason = reason;
  return out;
}

RelativePose GeometricExpert::estimate(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur, std::uint64_t seed,
                                       std::span<std::uint8_t> inlier_mask) {
  std::fill(inlier_mask.begin(), inlier_mask.end(), 0);
  reason_[0] = '\0';
  if (capacity_ == 0) return failed("not configured");
  if (xy_ref.size() != xy_cur.size()) return failed("bad input: reference and current point counts differ");
  if (inlier_mask.size() < xy_ref.size()) return failed("bad input: inlier_mask shorter than the point list");
  if (xy_ref.size() > static_cast<std::size_t>(capacity_)) {
    return failed(format_reason("bad input: %zu points exceed the configured %d", xy_ref.size(), capacity_));
  }
  const int n = static_cast<int>(xy_ref.size());
  const int min_support =
      std::max(params_.min_inliers, static_cast<int>(std::ceil(params_.min_inlier_ratio * static_cast<double>(n))));
  if (n < params_.min_inliers) {
    return failed(format_reason("too few points: %d, need %d", n, params_.min_inliers));
  }
  if (!load(xy_ref, xy_cur)) return failed("bad input: non-finite coordinates");

  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  const std::span<const std::uint8_t> mask_e(mask_e_.data(), n);
  const std::span<const std::uint8_t> mask_h(mask_h_.data(), n);
  const std::span<std::uint8_t> chosen(mask_union_.data(), n);
  const Fits fits = fit_models(n, seed);
  const bool e_ok = fits.e_inliers >= min_support;
  const bool h_ok = fits.h_inliers >= min_support;
  if (!e_ok && !h_ok) {
    return failed(format_reason("too few inliers: essential %d, homography %d of %d points, need %d", fits.e_inliers,
                                fits.h_inliers, n, min_support));
  }

  // Model selection on the points either model explains: points both reject
  // say nothing about which is right, and would favour E by their lower cap.
  // sigma comes from the essential residuals (one constraint, least biased
  // by the choice of model), within the refinement gate.
  const std::span<const double> err2_e(err2_e_.data(), n);
  const std::span<const double> err2_h(err2_h_.data(), n);
  const double thr2 = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  const double thr2_h = thr2 * (kChi2Dof2 / kChi2Dof1);
  const double sigma_nominal = params_.inlier_threshold_norm / std::sqrt(kChi2Dof1);
  double sigma = sigma_nominal;
  if (e_ok) {
    for (int i = 0; i < n; ++i) chosen[i] = err2_e[i] < kRefineGate * kRefineGate * thr2 ? 1 : 0;
    sigma = std::clamp(robust_sigma(err2_e, chosen, 1, std::span<double>(scratch_.data(), n)),
                       sigma_nominal / kSigmaRange, sigma_nominal * kSigmaRange);
  }
  bool use_h = !e_ok;
  bool planar_scene = !e_ok;
  double selection_trust = 1.0;
  if (e_ok && h_ok) {
    for (int i = 0; i < n; ++i) chosen[i] = (mask_e[i] | mask_h[i]) != 0 ? 1 : 0;
    const GricScore gric_e = compute_gric(kGricEssential, err2_e, chosen, sigma);
    const GricScore gric_h = compute_gric(kGricHomography, err2_h, chosen, sigma);
    // A homography that also covers nearly all of E's inliers means a
    // (nearly) planar scene, where the five-point pose has a twin: the
    // planar path, which knows how to tell them apart or refuse, takes it.
    // Coverage is counted within the refinement gate, where noise above the
    // nominal level does not yet thin out H's (two-constraint) inliers
    // faster than E's.
    int covered = 0;
    for (int i = 0; i < n; ++i) covered += mask_e[i] != 0 && err2_h[i] < kRefineGate * kRefineGate * thr2_h ? 1 : 0;
    planar_scene = covered >= kPlanarCoverage * fits.e_inliers;
    use_h = planar_scene || gric_h.score < gric_e.score;
    const double margin = std::abs(gric_h.score - gric_e.score) / std::max(gric_e.points, 1);
    selection_trust = std::clamp(0.5 + 0.5 * margin / kGricMarginForFullTrust, 0.5, 1.0);
  }

  // Pure rotation is a third model: if it explains the winner's support as
  // well (GRIC, 3 parameters), no translation is observable at all.
  const std::span<const std::uint8_t> support = use_h ? mask_h : mask_e;
  Mat3 R_rot;
  if (!fit_rotation(xr, xc, support, R_rot)) return failed("degenerate: the inlier bearings do not fix a rotation");
  const std::span<double> err2_r(err2_r_.data(), n);
  for (int i = 0; i < n; ++i) err2_r[i] = homography_sampson_sq(R_rot, xr[i], xc[i]);
  const GricScore gric_rot = compute_gric(kGricRotation, err2_r, support, sigma);
  const GricScore gric_won = use_h ? compute_gric(kGricHomography, err2_h, support, sigma)
                                   : compute_gric(kGricEssential, err2_e, support, sigma);
  // R is the Kabsch fit when no translation is detectable at all, and the
  // accepted model's own R when a translation is detected but too small to
  // triangulate with: there the model still accounts for the translation's
  // flow, which a pure rotation would absorb into R.
  auto rotation_only = [&](const Mat3& R, double parallax_deg, const char* why) {
    std::copy(support.begin(), support.end(), inlier_mask.begin());
    RelativePose out;
    out.model = RelativePoseModel::kRotationOnly;
    out.R_cur_ref = R;
    out.inliers = use_h ? fits.h_inliers : fits.e_inliers;
    out.confidence = static_cast<double>(out.inliers) / n;
    out.median_parallax_deg = parallax_deg;
    out.planar = h_ok;
    out.low_parallax = true;
    out.reason = why;
    return out;
  };
  if (gric_rot.score <= gric_won.score) {
    const double parallax = median_parallax_deg(R_rot, support);
    return rotation_only(R_rot, parallax,
                         format_reason("rotation only: parallax %.3f deg, no translation detected", parallax));
  }
  const double tan_min_parallax = det_tan(params_.min_parallax_deg * kDegToRad);
  auto parallax_trust = [&](double parallax_deg) {
    if (params_.min_parallax_deg <= 0) return 1.0;
    return std::min(1.0, parallax_deg / (kFullTrustParallaxMultiple * params_.min_parallax_deg));
  };

  const char* fallback = "";
  if (use_h) {
    PlanarPoseParams planar_params;
    planar_params.essential_threshold_sq = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
    const PlanarPose planar = choose_planar_pose(fits.H, xr, xc, mask_h, planar_params);
    if (planar.ok && (planar.pure_rotation || planar.translation_over_depth < tan_min_parallax)) {
      return rotation_only(R_rot, median_parallax_deg(R_rot, support),
                           format_reason("rotation only: homography translation %.4f of the plane depth",
                                         planar.translation_over_depth));
    }
    if (planar.ok) {
      std::copy(mask_h.begin(), mask_h.end(), chosen.begin());
      const int inliers = keep_in_front(planar.pose, xr, xc, chosen);
      const double parallax = median_parallax_deg(planar.pose.R_cur_ref, chosen);
      const bool low_parallax = parallax < params_.min_parallax_deg;
      if (planar.ambiguous && !(low_parallax && planar.alternative_rotation_deg < kRotationAgreementDeg)) {
        // Both decompositions reproduce every correspondence and keep every
        // point visible; the five-point model has the same two-fold
        // ambiguity on a plane. Picking one would be a coin toss.
        return failed(format_reason("planar: two decompositions fit equally well (rotations %.1f deg apart)",
                                    planar.alternative_rotation_deg));
      }
      if (low_parallax) {
        return rotation_only(planar.pose.R_cur_ref, parallax,
                             format_reason("rotation only: parallax %.3f deg", parallax));
      }
      std::copy(chosen.begin(), chosen.end(), inlier_mask.begin());
      RelativePose out;
      out.model = RelativePoseModel::kHomography;
      out.R_cur_ref = planar.pose.R_cur_ref;
      out.t_cur_ref = planar.pose.t_cur_ref;
      out.inliers = inliers;
      out.median_parallax_deg = parallax;
      out.planar = true;
      out.confidence = static_cast<double>(inliers) / n * parallax_trust(parallax) * selection_trust;
      out.reason = "planar: the homography explains the inliers";
      return out;
    }
    if (planar_scene) return failed("planar: no physically possible homography decomposition");
    fallback = "planar decomposition failed: essential used";
    selection_trust = 0.5;
  }

  std::copy(mask_e.begin(), mask_e.end(), chosen.begin());
  const int inliers = keep_in_front(fits.e_pose, xr, xc, chosen);
  if (inliers < min_support) {
    return failed(format_reason("cheirality: %d of %d inliers in front of both cameras, need %d", inliers,
                                fits.e_inliers, min_support));
  }
  const double parallax = median_parallax_deg(fits.e_pose.R_cur_ref, chosen);
  if (parallax < params_.min_parallax_deg) {
    return rotation_only(fits.e_pose.R_cur_ref, parallax, format_reason("rotation only: parallax %.3f deg", parallax));
  }
  std::copy(chosen.begin(), chosen.end(), inlier_mask.begin());
  RelativePose out;
  out.model = RelativePoseModel::kEssential;
  out.R_cur_ref = fits.e_pose.R_cur_ref;
  out.t_cur_ref = fits.e_pose.t_cur_ref;
  out.inliers = inliers;
  out.median_parallax_deg = parallax;
  out.confidence = static_cast<double>(inliers) / n * parallax_trust(parallax) * selection_trust;
  out.reason = fallback;
  return out;
}

}  // namespace uno
