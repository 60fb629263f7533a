// The bundle adjuster's set-up (layout of the unknowns, the residuals in
// use, the scale gauge) and its Levenberg-Marquardt loop; the cost is in
// bundle_cost.cpp, the normal equations in bundle_system.cpp.
#include "backend/bundle_adjuster.hpp"

#include <algorithm>
#include <cmath>

#include "backend/bundle_blocks.hpp"
#include "backend/inverse_depth_reprojection.hpp"

namespace uno {

using bundle::at;
using bundle::camera_centre;
using bundle::kInfinity;

namespace {

constexpr double kMaxLambda = 1e16;
// Below this the centres of the scale-gauge keyframes coincide: no direction.
constexpr double kMinGaugeDistance_m = 1e-9;

}  // namespace

const char* BundleAdjuster::prepare(const BundleProblem& problem, bool free_first_pose) {
  problem_ = &problem;
  const int K = problem.num_keyframes();
  if (K < 1) return "bundle adjuster: no keyframes";
  if (!(options_.huber_delta_norm > 0.0)) return "bundle adjuster: huber_delta_norm must be > 0";
  if (options_.max_iterations < 0) return "bundle adjuster: max_iterations must be >= 0";

  // Keyframe-major layout [pose k, affine k]: blocks stay keyframe-aligned
  // and the order of unknowns (hence the arithmetic) is fixed by the input.
  // [pose k, affine k, brightness k]: blocks stay keyframe-aligned.
  photometric_on_ = !free_first_pose && options_.photometric_weight > 0.0 && problem.camera() != nullptr &&
                    problem.num_photometric_points() > 0;
  if (photometric_on_ && (options_.photometric_levels < 1 || options_.photometric_levels > kMaxPhotometricLevels))
    return "bundle adjuster: photometric_levels outside [1, kMaxPhotometricLevels]";
  num_reduced_ = 0;
  for (int k = 0; k < K; ++k) {
    const BundleKeyframe& kf = problem.keyframe(k);
    const bool fixed = (k == 0 && !free_first_pose) || kf.pose_fixed;
    pose_offset_[at(k)] = fixed ? -1 : num_reduced_;
    if (!fixed) num_reduced_ += kPoseDof;
    affine_offset_[at(k)] = kf.has_affine ? num_reduced_ : -1;
    if (kf.has_affine) num_reduced_ += kAffineDof;
    brightness_offset_[at(k)] = -1;
    if (photometric_on_) layout_brightness(k);
  }

  const MarginalPrior& prior = problem.marginal_prior();
  if (prior.num_blocks < 0 || prior.num_blocks > kMaxPriorBlocks)
    return "bundle adjuster: marginal prior has too many blocks";
  for (int b = 0; b < prior.num_blocks; ++b) {
    if (prior.keyframe[at(b)] < 0 || prior.keyframe[at(b)] >= K)
      return "bundle adjuster: marginal prior on an unknown keyframe";
  }

  group_observations();
  load_state(problem, &state_);
  select_residuals();
  return choose_scale_gauge();
}

void BundleAdjuster::group_observations() {
  const BundleProblem& problem = *problem_;
  const int L = problem.num_landmarks();
  const int O = problem.num_observations();
  // Stable counting sort by landmark.
  std::fill(landmark_obs_begin_.begin(), landmark_obs_begin_.begin() + L + 1, 0);
  for (int o = 0; o < O; ++o) ++landmark_obs_begin_[at(problem.observation(o).landmark + 1)];
  for (int l = 0; l < L; ++l) landmark_obs_begin_[at(l + 1)] += landmark_obs_begin_[at(l)];
  std::copy(landmark_obs_begin_.begin(), landmark_obs_begin_.begin() + L, obs_cursor_.begin());
  for (int o = 0; o < O; ++o) obs_by_landmark_[at(obs_cursor_[at(problem.observation(o).landmark)]++)] = o;
}

void BundleAdjuster::select_residuals() {
  const BundleProblem& problem = *problem_;
  // Residuals that cannot be evaluated at the start stay out of the whole
  // solve, so that the cost function does not change between iterations.
  for (int o = 0; o < problem.num_observations(); ++o) {
    const BundleObservation& ob = problem.observation(o);
    const BundleLandmark& lm = problem.landmark(ob.landmark);
    const SE3 T_target_host = state_.T_cam_world[at(ob.keyframe)] * state_.T_cam_world[at(lm.host_keyframe)].inverse();
    obs_used_[at(o)] = is_projectable(inverse_depth_point_in_target(T_target_host, lm.xy_host, lm.inv_depth_per_m));
  }
  for (int l = 0; l < problem.num_landmarks(); ++l) {
    const BundleLandmark& lm = problem.landmark(l);
    const BundleKeyframe& host = problem.keyframe(lm.host_keyframe);
    prior_used_[at(l)] = lm.has_prior() && host.affine_scale * lm.prior_depth + host.affine_shift_m > 0.0;
  }
  select_geometric();
}

const char* BundleAdjuster::choose_scale_gauge() {
  // Only when it constrains a free pose.
  const int K = problem_->num_keyframes();
  const ScaleGauge& gauge = problem_->scale_gauge();
  gauge_a_ = gauge_b_ = -1;
  if (K >= 2 && gauge.keyframe_a >= 0 && gauge.keyframe_a < K && gauge.keyframe_b >= 0 && gauge.keyframe_b < K &&
      gauge.keyframe_a != gauge.keyframe_b &&
      (pose_offset_[at(gauge.keyframe_a)] >= 0 || pose_offset_[at(gauge.keyframe_b)] >= 0)) {
    gauge_a_ = gauge.keyframe_a;
    gauge_b_ = gauge.keyframe_b;
    const Vec3 baseline = camera_centre(state_.T_cam_world[at(gauge_b_)]) -
                          camera_centre(state_.T_cam_world[at(gauge_a_)]);
    if (baseline.norm() < kMinGaugeDistance_m) return "bundle adjuster: scale-gauge keyframes share one centre";
    gauge_distance_m_ = gauge.distance_m > 0.0 ? gauge.distance_m : baseline.norm();
  }
  return "";
}

void BundleAdjuster::load_state(const BundleProblem& problem, WindowState* state) const {
  for (int k = 0; k < problem.num_keyframes(); ++k) {
    const BundleKeyframe& kf = problem.keyframe(k);
    state->T_cam_world[at(k)] = kf.T_cam_world;
    state->affine_scale[at(k)] = kf.affine_scale;
    state->affine_shift_m[at(k)] = kf.affine_shift_m;
    state->brightness_a[at(k)] = kf.brightness_a;
    state->brightness_b[at(k)] = kf.brightness_b;
  }
  for (int l = 0; l < problem.num_landmarks(); ++l) state->inv_depth_per_m[at(l)] = problem.landmark(l).inv_depth_per_m;
  for (int p = 0; p < problem.num_photometric_points(); ++p)
    state->point_inv_depth_per_m[at(p)] = problem.photometric_point(p).inv_depth_per_m;
}

double BundleAdjuster::cost(const BundleProblem& problem) {
  const char* reason = prepare(problem);
  if (*reason != '\0') return kInfinity;
  return evaluate_cost(state_);
}

bool BundleAdjuster::marginalize_first_keyframe(const BundleProblem& problem, MarginalPrior* out) {
  out->num_blocks = 0;
  const int K = problem.num_keyframes();
  if (K < 2 || *prepare(problem, /*free_first_pose=*/true) != '\0') return false;
  for (int k = 0; k < K; ++k) {
    if (pose_offset_[at(k)] != kPoseDof * k || affine_offset_[at(k)] >= 0) return false;  // every pose free, no affine
  }
  gauge_a_ = gauge_b_ = -1;  // the scale gauge is the window's choice, not information
  build_system(state_, /*lambda=*/0.0);
  const Eigen::LLT<Mat6> llt_00(S_.topLeftCorner<6, 6>());
  if (llt_00.info() != Eigen::Success) return false;
  const int r = num_reduced_ - kPoseDof;
  // Fixed-size, zero-padded blocks: H_m = S_rr - S_r0 S_00^-1 S_0r, b_m = g_r - S_r0 S_00^-1 g_0.
  Eigen::Matrix<double, kPoseDof, kMaxPriorDof> S_0r = Eigen::Matrix<double, kPoseDof, kMaxPriorDof>::Zero();
  S_0r.leftCols(r) = S_.block(0, kPoseDof, kPoseDof, r);
  const Eigen::Matrix<double, kPoseDof, kMaxPriorDof> X = llt_00.solve(S_0r);
  MarginalPrior::Matrix S_rr = MarginalPrior::Matrix::Zero();
  S_rr.topLeftCorner(r, r) = S_.block(kPoseDof, kPoseDof, r, r);
  MarginalPrior::Vector g_r = MarginalPrior::Vector::Zero();
  g_r.head(r) = g_red_.segment(kPoseDof, r);
  const Vec6 g_0 = g_red_.head<6>();
  out->H = S_rr - S_0r.transpose() * X;
  out->H = 0.5 * (out->H + out->H.transpose()).eval();
  out->b = g_r - X.transpose() * g_0;
  out->num_blocks = K - 1;
  for (int b = 0; b < K - 1; ++b) {
    out->keyframe[at(b)] = b + 1;
    out->T_cam_world_lin[at(b)] = state_.T_cam_world[at(b + 1)];
  }
  return true;
}

double BundleAdjuster::max_gradient() const {
  const int L = problem_->num_landmarks();
  const double m = std::max(num_reduced_ > 0 ? g_c_.head(num_reduced_).cwiseAbs().maxCoeff() : 0.0,
                            L > 0 ? Eigen::Map<const Eigen::VectorXd>(g_l_.data(), L).cwiseAbs().maxCoeff() : 0.0);
  return photometric_on_ ? std::max(m, photometric_max_abs(/*gradient=*/true)) : m;
}

double BundleAdjuster::max_step() const {
  const int L = problem_->num_landmarks();
  const double m = std::max(num_reduced_ > 0 ? dx_c_.cwiseAbs().maxCoeff() : 0.0,
                            L > 0 ? Eigen::Map<const Eigen::VectorXd>(dx_l_.data(), L).cwiseAbs().maxCoeff() : 0.0);
  return photometric_on_ ? std::max(m, photometric_max_abs(/*gradient=*/false)) : m;
}

// Own loop, not minimize_lm: the inverse depths are eliminated by the Schur
// complement (a dynamic-size reduced system) and the damping follows Nielsen.
double BundleAdjuster::iterate(double cost, BundleReport* report) {
  double lambda = options_.initial_lambda;
  double nu = 2.0;
  while (report->iterations < options_.max_iterations && lambda < kMaxLambda) {
    build_system(state_, lambda);
    if (max_gradient() <= options_.gradient_tolerance) {
      report->converged = true;
      break;
    }
    ++report->iterations;
    dx_c_.setZero(num_reduced_);
    if (num_reduced_ > 0) {
      llt_.compute(S_);
      if (llt_.info() != Eigen::Success) {  // not positive definite: damp harder
        lambda *= nu;
        nu *= 2.0;
        continue;
      }
      dx_c_ = -g_red_;
      llt_.solveInPlace(dx_c_);
    }
    compute_trial(state_);
    const double max_step_size = max_step();
    const double trial_cost = evaluate_cost(trial_);
    const double predicted = predicted_reduction();
    const double actual = cost - trial_cost;
    if (std::isfinite(trial_cost) && actual > 0.0 && predicted > 0.0) {
      // Nielsen's damping update: shrink lambda the more the model is trusted.
      const double rho = actual / predicted;
      const double centred = 2.0 * rho - 1.0;
      lambda *= std::max(1.0 / 3.0, 1.0 - centred * centred * centred);
      nu = 2.0;
      state_ = trial_;
      ++report->accepted_steps;
      const double previous = cost;
      cost = trial_cost;
      if (actual <= options_.function_tolerance * previous || max_step_size <= options_.step_tolerance) {
        report->converged = true;
        break;
      }
    } else {
      if (max_step_size <= options_.step_tolerance) {  // nothing left to gain
        report->converged = true;
        break;
      }
      lambda *= nu;
      nu *= 2.0;
    }
  }
  return cost;
}

void BundleAdjuster::write_back(BundleProblem& problem) const {
  for (int k = 0; k < problem.num_keyframes(); ++k) {
    BundleKeyframe& kf = problem.keyframe(k);
    kf.T_cam_world = state_.T_cam_world[at(k)];
    kf.affine_scale = state_.affine_scale[at(k)];
    kf.affine_shift_m = state_.affine_shift_m[at(k)];
    kf.brightness_a = state_.brightness_a[at(k)];
    kf.brightness_b = state_.brightness_b[at(k)];
  }
  for (int l = 0; l < problem.num_landmarks(); ++l) problem.landmark(l).inv_depth_per_m = state_.inv_depth_per_m[at(l)];
  for (int p = 0; p < problem.num_photometric_points(); ++p)
    problem.photometric_point(p).inv_depth_per_m = state_.point_inv_depth_per_m[at(p)];
}

BundleReport BundleAdjuster::solve(BundleProblem& problem) {
  BundleReport report;
  report.reason = prepare(problem);
  if (*report.reason != '\0') return report;
  report.ok = true;
  for (int o = 0; o < problem.num_observations(); ++o) report.valid_observations += obs_used_[at(o)];

  if (photometric_on_) {
    report.final_cost = solve_photometric_levels(&report);
  } else {
    report.initial_cost = evaluate_cost(state_);
    report.final_cost = iterate(report.initial_cost, &report);
  }
  (void)evaluate_cost(state_);  // the terms of the final state
  report.final_terms = terms_;
  report.inlier_observations = count_inliers(state_);
  write_back(problem);
  return report;
}

}  // namespace uno
