#include "geometry/geometric_expert.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <numbers>

#include "core/det_math.hpp"
#include "core/median.hpp"
#include "geometry/cheirality.hpp"
#include "geometry/homography.hpp"
#include "geometry/model_selection.hpp"
#include "geometry/planar_pose.hpp"
#include "geometry/rotation_fit.hpp"
#include "geometry/triangulation.hpp"

namespace uno {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr double kDegToRad = std::numbers::pi / 180.0;

// The noise estimate for GRIC stays within this factor of the one implied
// by the threshold (a handful of residuals must not swing it arbitrarily).
constexpr double kSigmaRange = 4.0;
// Two ambiguous plane decompositions whose rotations agree this closely
// still give a usable rotation-only answer.
constexpr double kRotationAgreementDeg = 0.1;

// Confidence shaping (see RelativePose::confidence).
constexpr double kFullTrustParallaxMultiple = 3.0;
constexpr double kGricMarginForFullTrust = 1.0;  // GRIC units per scored point

}  // namespace

// The outcome of model selection, and what every decision after it reads.
struct GeometricExpert::Selection {
  int n = 0;
  int min_support = 0;
  bool h_ok = false;
  bool use_h = false;         // the homography won (or E has too little support)
  bool planar_scene = false;  // H covers nearly all of E's inliers
  double selection_trust = 1.0;
  double sigma = 0.0;                     // noise estimate for GRIC
  std::span<const std::uint8_t> support;  // the winner's inliers
  int support_inliers = 0;
};

double GeometricExpert::median_parallax_deg(const Mat3& R_cur_ref, std::span<const std::uint8_t> mask) {
  int count = 0;
  for (std::size_t i = 0; i < mask.size(); ++i) {
    if (mask[i] != 0) scratch_[count++] = ray_angle_rad(R_cur_ref, x_ref_[i], x_cur_[i]);
  }
  if (count == 0) return 0;
  return upper_median_in_place(std::span<double>(scratch_.data(), static_cast<std::size_t>(count))) * kRadToDeg;
}

double GeometricExpert::parallax_trust(double parallax_deg) const {
  if (params_.min_parallax_deg <= 0) return 1.0;
  return std::min(1.0, parallax_deg / (kFullTrustParallaxMultiple * params_.min_parallax_deg));
}

const char* GeometricExpert::format_reason(const char* format, ...) {
  va_list args;
  va_start(args, format);
  std::vsnprintf(reason_, kReasonCapacity, format, args);
  va_end(args);
  return reason_;
}

RelativePose GeometricExpert::failed(ExpertStatus status, const char* reason) {
  RelativePose out;
  out.status = status;
  out.model = RelativePoseModel::kFailed;
  out.reason = reason;
  return out;
}

std::optional<RelativePose> GeometricExpert::check_input(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur,
                                                         std::span<const std::uint8_t> inlier_mask) {
  if (capacity_ == 0) return failed(ExpertStatus::kNotConfigured, "not configured");
  if (xy_ref.size() != xy_cur.size()) {
    return failed(ExpertStatus::kBadInput, "bad input: reference and current point counts differ");
  }
  if (inlier_mask.size() < xy_ref.size()) {
    return failed(ExpertStatus::kBadInput, "bad input: inlier_mask shorter than the point list");
  }
  if (xy_ref.size() > static_cast<std::size_t>(capacity_)) {
    return failed(ExpertStatus::kBadInput,
                  format_reason("bad input: %zu points exceed the configured %d", xy_ref.size(), capacity_));
  }
  const int n = static_cast<int>(xy_ref.size());
  if (n < params_.min_inliers) {
    return failed(ExpertStatus::kTooFewPoints, format_reason("too few points: %d, need %d", n, params_.min_inliers));
  }
  if (!load(xy_ref, xy_cur)) return failed(ExpertStatus::kBadInput, "bad input: non-finite coordinates");
  return std::nullopt;
}

PoseHypothesis GeometricExpert::propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) {
  return estimate(edge.xy_ref, edge.xy_cur, edge.seed, inlier_mask);
}

RelativePose GeometricExpert::estimate(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur, std::uint64_t seed,
                                       std::span<std::uint8_t> inlier_mask) {
  std::fill(inlier_mask.begin(), inlier_mask.end(), 0);
  reason_[0] = '\0';
  std::optional<RelativePose> out = check_input(xy_ref, xy_cur, inlier_mask);
  if (!out) out = estimate_loaded(static_cast<int>(xy_ref.size()), seed, inlier_mask);
  out->points = static_cast<int>(xy_ref.size());
  return *out;
}

RelativePose GeometricExpert::estimate_loaded(int n, std::uint64_t seed, std::span<std::uint8_t> inlier_mask) {
  const int min_support = std::max(params_.min_inliers,
                                   static_cast<int>(std::ceil(params_.min_inlier_ratio * static_cast<double>(n))));
  const Fits fits = fit_models(n, seed);
  if (fits.e_inliers < min_support && fits.h_inliers < min_support) {
    return failed(ExpertStatus::kTooFewInliers,
                  format_reason("too few inliers: essential %d, homography %d of %d points, need %d", fits.e_inliers,
                                fits.h_inliers, n, min_support));
  }
  const Selection sel = select_model(fits, n, min_support);
  Mat3 R_rot;
  if (std::optional<RelativePose> out = decide_rotation(sel, inlier_mask, &R_rot)) return *out;
  const char* fallback = "";
  Selection essential = sel;
  if (sel.use_h) {
    if (std::optional<RelativePose> out = decide_planar(fits, sel, R_rot, inlier_mask)) return *out;
    if (sel.planar_scene) {
      return failed(ExpertStatus::kNoPlanarDecomposition, "planar: no physically possible homography decomposition");
    }
    fallback = "planar decomposition failed: essential used";
    essential.selection_trust = 0.5;
  }
  return decide_essential(fits, essential, fallback, inlier_mask);
}

// sigma comes from the essential residuals (one constraint, least biased
// by the choice of model), within the refinement gate.
double GeometricExpert::noise_sigma(int n, bool e_ok) {
  const double thr2 = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  const double sigma_nominal = params_.inlier_threshold_norm / std::sqrt(kChi2Dof1);
  if (!e_ok) return sigma_nominal;
  const std::span<const double> err2_e(err2_e_.data(), n);
  const std::span<std::uint8_t> chosen(mask_union_.data(), n);
  for (int i = 0; i < n; ++i) chosen[i] = err2_e[i] < kRefineGate * kRefineGate * thr2 ? 1 : 0;
  return std::clamp(robust_sigma(err2_e, chosen, 1, std::span<double>(scratch_.data(), n)), sigma_nominal / kSigmaRange,
                    sigma_nominal * kSigmaRange);
}

// Model selection on the points either model explains: points both reject
// say nothing about which is right, and would favour E by their lower cap.
GeometricExpert::Selection GeometricExpert::select_model(const Fits& fits, int n, int min_support) {
  Selection sel;
  sel.n = n;
  sel.min_support = min_support;
  const bool e_ok = fits.e_inliers >= min_support;
  sel.h_ok = fits.h_inliers >= min_support;
  sel.sigma = noise_sigma(n, e_ok);
  sel.use_h = !e_ok;
  sel.planar_scene = !e_ok;
  if (e_ok && sel.h_ok) {
    const std::span<const std::uint8_t> mask_e(mask_e_.data(), n);
    const std::span<const std::uint8_t> mask_h(mask_h_.data(), n);
    const std::span<const double> err2_e(err2_e_.data(), n);
    const std::span<const double> err2_h(err2_h_.data(), n);
    const std::span<std::uint8_t> chosen(mask_union_.data(), n);
    const double thr2_h = params_.inlier_threshold_norm * params_.inlier_threshold_norm * (kChi2Dof2 / kChi2Dof1);
    for (int i = 0; i < n; ++i) chosen[i] = (mask_e[i] | mask_h[i]) != 0 ? 1 : 0;
    const GricScore gric_e = compute_gric(kGricEssential, err2_e, chosen, sel.sigma);
    const GricScore gric_h = compute_gric(kGricHomography, err2_h, chosen, sel.sigma);
    // A homography that also covers nearly all of E's inliers means a
    // (nearly) planar scene, where the five-point pose has a twin: the
    // planar path, which knows how to tell them apart or refuse, takes it.
    // Coverage is counted within the refinement gate, where noise above the
    // nominal level does not yet thin out H's (two-constraint) inliers
    // faster than E's.
    int covered = 0;
    for (int i = 0; i < n; ++i) covered += mask_e[i] != 0 && err2_h[i] < kRefineGate * kRefineGate * thr2_h ? 1 : 0;
    sel.planar_scene = covered >= kPlanarCoverage * fits.e_inliers;
    sel.use_h = sel.planar_scene || gric_h.score < gric_e.score;
    const double margin = std::abs(gric_h.score - gric_e.score) / std::max(gric_e.points, 1);
    sel.selection_trust = std::clamp(0.5 + 0.5 * margin / kGricMarginForFullTrust, 0.5, 1.0);
  }
  sel.support = std::span<const std::uint8_t>(sel.use_h ? mask_h_.data() : mask_e_.data(), n);
  sel.support_inliers = sel.use_h ? fits.h_inliers : fits.e_inliers;
  return sel;
}

// Pure rotation is a third model: if it explains the winner's support as
// well (GRIC, 3 parameters), no translation is observable at all. R_rot
// (the Kabsch fit) is also the rotation the planar decision falls back to.
std::optional<RelativePose> GeometricExpert::decide_rotation(const Selection& sel, std::span<std::uint8_t> inlier_mask,
                                                             Mat3* R_rot) {
  const int n = sel.n;
  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  if (!fit_rotation(xr, xc, sel.support, *R_rot)) {
    return failed(ExpertStatus::kDegenerate, "degenerate: the inlier bearings do not fix a rotation");
  }
  const std::span<double> err2_r(err2_r_.data(), n);
  for (int i = 0; i < n; ++i) err2_r[i] = homography_sampson_sq(*R_rot, xr[i], xc[i]);
  const GricScore gric_rot = compute_gric(kGricRotation, err2_r, sel.support, sel.sigma);
  const GricScore gric_won = sel.use_h ? compute_gric(kGricHomography, std::span<const double>(err2_h_.data(), n),
                                                      sel.support, sel.sigma)
                                       : compute_gric(kGricEssential, std::span<const double>(err2_e_.data(), n),
                                                      sel.support, sel.sigma);
  if (!(gric_rot.score <= gric_won.score)) return std::nullopt;
  const double parallax = median_parallax_deg(*R_rot, sel.support);
  return rotation_only(sel, *R_rot, parallax,
                       format_reason("rotation only: parallax %.3f deg, no translation detected", parallax),
                       inlier_mask);
}

// R is the Kabsch fit when no translation is detectable at all, and the
// accepted model's own R when a translation is detected but too small to
// triangulate with: there the model still accounts for the translation's
// flow, which a pure rotation would absorb into R.
RelativePose GeometricExpert::rotation_only(const Selection& sel, const Mat3& R, double parallax_deg, const char* why,
                                            std::span<std::uint8_t> inlier_mask) const {
  std::copy(sel.support.begin(), sel.support.end(), inlier_mask.begin());
  RelativePose out;
  out.status = ExpertStatus::kRotationOnly;
  out.model = RelativePoseModel::kRotationOnly;
  out.R_cur_ref = R;
  out.inliers = sel.support_inliers;
  out.confidence = static_cast<double>(out.inliers) / sel.n;
  out.median_parallax_deg = parallax_deg;
  out.planar = sel.h_ok;
  out.low_parallax = true;
  out.reason = why;
  return out;
}

// nullopt: the homography has no physically possible decomposition.
std::optional<RelativePose> GeometricExpert::decide_planar(const Fits& fits, const Selection& sel, const Mat3& R_rot,
                                                           std::span<std::uint8_t> inlier_mask) {
  const int n = sel.n;
  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  const std::span<const std::uint8_t> mask_h(mask_h_.data(), n);
  const std::span<std::uint8_t> chosen(mask_union_.data(), n);
  PlanarPoseParams planar_params;
  planar_params.essential_threshold_sq = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  const PlanarPose planar = choose_planar_pose(fits.H, xr, xc, mask_h, planar_params);
  if (!planar.ok) return std::nullopt;
  const double tan_min_parallax = det_tan(params_.min_parallax_deg * kDegToRad);
  if (planar.pure_rotation || planar.translation_over_depth < tan_min_parallax) {
    return rotation_only(sel, R_rot, median_parallax_deg(R_rot, sel.support),
                         format_reason("rotation only: homography translation %.4f of the plane depth",
                                       planar.translation_over_depth),
                         inlier_mask);
  }
  std::copy(mask_h.begin(), mask_h.end(), chosen.begin());
  const int inliers = keep_in_front(planar.pose, xr, xc, chosen);
  const double parallax = median_parallax_deg(planar.pose.R_cur_ref, chosen);
  const bool low_parallax = parallax < params_.min_parallax_deg;
  if (planar.ambiguous && !(low_parallax && planar.alternative_rotation_deg < kRotationAgreementDeg)) {
    // Both decompositions reproduce every correspondence and keep every
    // point visible; the five-point model has the same two-fold
    // ambiguity on a plane. Picking one would be a coin toss.
    return failed(ExpertStatus::kAmbiguousPlane,
                  format_reason("planar: two decompositions fit equally well (rotations %.1f deg apart)",
                                planar.alternative_rotation_deg));
  }
  if (low_parallax) {
    return rotation_only(sel, planar.pose.R_cur_ref, parallax,
                         format_reason("rotation only: parallax %.3f deg", parallax), inlier_mask);
  }
  return pose_answer(RelativePoseModel::kHomography, planar.pose, inliers, parallax, sel,
                     "planar: the homography explains the inliers", inlier_mask);
}

RelativePose GeometricExpert::decide_essential(const Fits& fits, const Selection& sel, const char* fallback,
                                               std::span<std::uint8_t> inlier_mask) {
  const int n = sel.n;
  const std::span<const Vec3> xr(x_ref_.data(), n);
  const std::span<const Vec3> xc(x_cur_.data(), n);
  const std::span<const std::uint8_t> mask_e(mask_e_.data(), n);
  const std::span<std::uint8_t> chosen(mask_union_.data(), n);
  std::copy(mask_e.begin(), mask_e.end(), chosen.begin());
  const int inliers = keep_in_front(fits.e_pose, xr, xc, chosen);
  if (inliers < sel.min_support) {
    return failed(ExpertStatus::kCheirality,
                  format_reason("cheirality: %d of %d inliers in front of both cameras, need %d", inliers,
                                fits.e_inliers, sel.min_support));
  }
  const double parallax = median_parallax_deg(fits.e_pose.R_cur_ref, chosen);
  if (parallax < params_.min_parallax_deg) {
    return rotation_only(sel, fits.e_pose.R_cur_ref, parallax,
                         format_reason("rotation only: parallax %.3f deg", parallax), inlier_mask);
  }
  return pose_answer(RelativePoseModel::kEssential, fits.e_pose, inliers, parallax, sel, fallback, inlier_mask);
}

// A full answer (R and unit t) on the inliers in mask_union_.
RelativePose GeometricExpert::pose_answer(RelativePoseModel model, const PoseCandidate& pose, int inliers,
                                          double parallax_deg, const Selection& sel, const char* reason,
                                          std::span<std::uint8_t> inlier_mask) const {
  std::copy_n(mask_union_.begin(), sel.n, inlier_mask.begin());
  RelativePose out;
  out.status = ExpertStatus::kPose;
  out.model = model;
  out.R_cur_ref = pose.R_cur_ref;
  out.t_cur_ref = pose.t_cur_ref;
  out.inliers = inliers;
  out.median_parallax_deg = parallax_deg;
  out.planar = model == RelativePoseModel::kHomography;
  out.confidence = static_cast<double>(inliers) / sel.n * parallax_trust(parallax_deg) * sel.selection_trust;
  out.reason = reason;
  return out;
}

}  // namespace uno
