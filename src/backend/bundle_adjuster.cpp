#include "backend/bundle_adjuster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "backend/depth_prior_residual.hpp"
#include "backend/inverse_depth_reprojection.hpp"
#include "backend/relative_pose_residual.hpp"
#include "backend/se3_tangent.hpp"
#include "pose/robust_loss.hpp"

namespace uno {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// Marquardt damping scales the diagonal; this floor keeps unknowns that the
// data barely constrain (e.g. an affine map with few priors) damped too.
constexpr double kMinDampingDiagonal = 1e-9;
constexpr double kMaxLambda = 1e16;
// Below this the centres of the scale-gauge keyframes coincide: no direction.
constexpr double kMinGaugeDistance_m = 1e-9;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Adds the (rows x cols) block M at (ra, rb) to the upper triangle of the
// symmetric S (the mirrored block when ra > rb). Blocks of different
// keyframes never overlap partially: offsets are keyframe-aligned.
template <typename Matrix, typename Derived>
void add_upper(Matrix& S, int ra, int rb, const Eigen::MatrixBase<Derived>& M) {
  if (ra <= rb) {
    S.block(ra, rb, M.rows(), M.cols()) += M;
  } else {
    S.block(rb, ra, M.cols(), M.rows()) += M.transpose();
  }
}

// Centre of a camera in the world: c = -R^T t.
Vec3 camera_centre(const SE3& T_cam_world) {
  return -(T_cam_world.rotation().transpose() * T_cam_world.translation());
}

// S(ra + i, rb + j) += sum_r A(r, i) * B(r, j) for 2x6 A, B: straight into
// S, no 6x6 temporary (this and the next are the inner loop of the solve).
template <typename Matrix>
void add_At_B(Matrix& S, int ra, int rb, const Mat26& A, const Mat26& B) {
  for (int j = 0; j < 6; ++j) {
    double* column = S.col(rb + j).data() + ra;
    const double b0 = B(0, j), b1 = B(1, j);
    for (int i = 0; i < 6; ++i) column[i] += A(0, i) * b0 + A(1, i) * b1;
  }
}

// The upper triangle of S(r.., r..) += A^T A (the lower one is never read).
template <typename Matrix>
void add_At_A_upper(Matrix& S, int r, const Mat26& A, const Mat26& wA) {
  for (int j = 0; j < 6; ++j) {
    double* column = S.col(r + j).data() + r;
    const double b0 = wA(0, j), b1 = wA(1, j);
    for (int i = 0; i <= j; ++i) column[i] += A(0, i) * b0 + A(1, i) * b1;
  }
}

}  // namespace

const char* BundleAdjuster::prepare(const BundleProblem& problem, bool free_first_pose) {
  problem_ = &problem;
  const int K = problem.num_keyframes();
  const int L = problem.num_landmarks();
  const int O = problem.num_observations();
  if (K < 1) return "bundle adjuster: no keyframes";
  if (!(options_.huber_delta_norm > 0.0)) return "bundle adjuster: huber_delta_norm must be > 0";
  if (options_.max_iterations < 0) return "bundle adjuster: max_iterations must be >= 0";

  // Keyframe-major layout [pose k, affine k]: blocks stay keyframe-aligned
  // and the order of unknowns (hence the arithmetic) is fixed by the input.
  num_reduced_ = 0;
  for (int k = 0; k < K; ++k) {
    const BundleKeyframe& kf = problem.keyframe(k);
    const bool fixed = (k == 0 && !free_first_pose) || kf.pose_fixed;
    pose_offset_[at(k)] = fixed ? -1 : num_reduced_;
    if (!fixed) num_reduced_ += kPoseDof;
    affine_offset_[at(k)] = kf.has_affine ? num_reduced_ : -1;
    if (kf.has_affine) num_reduced_ += kAffineDof;
  }

  const MarginalPrior& prior = problem.marginal_prior();
  if (prior.num_blocks < 0 || prior.num_blocks > kMaxPriorBlocks) return "bundle adjuster: marginal prior has too many blocks";
  for (int b = 0; b < prior.num_blocks; ++b) {
    if (prior.keyframe[at(b)] < 0 || prior.keyframe[at(b)] >= K) return "bundle adjuster: marginal prior on an unknown keyframe";
  }

  // Group the observations by landmark (stable counting sort).
  std::fill(landmark_obs_begin_.begin(), landmark_obs_begin_.begin() + L + 1, 0);
  for (int o = 0; o < O; ++o) ++landmark_obs_begin_[at(problem.observation(o).landmark + 1)];
  for (int l = 0; l < L; ++l) landmark_obs_begin_[at(l + 1)] += landmark_obs_begin_[at(l)];
  std::copy(landmark_obs_begin_.begin(), landmark_obs_begin_.begin() + L, obs_cursor_.begin());
  for (int o = 0; o < O; ++o) obs_by_landmark_[at(obs_cursor_[at(problem.observation(o).landmark)]++)] = o;

  load_state(problem, &state_);

  // Residuals that cannot be evaluated at the start stay out of the whole
  // solve, so that the cost function does not change between iterations.
  for (int o = 0; o < O; ++o) {
    const BundleObservation& ob = problem.observation(o);
    const BundleLandmark& lm = problem.landmark(ob.landmark);
    const SE3 T_target_host = state_.T_cam_world[at(ob.keyframe)] * state_.T_cam_world[at(lm.host_keyframe)].inverse();
    obs_used_[at(o)] = is_projectable(inverse_depth_point_in_target(T_target_host, lm.xy_host, lm.inv_depth_per_m));
  }
  for (int l = 0; l < L; ++l) {
    const BundleLandmark& lm = problem.landmark(l);
    const BundleKeyframe& host = problem.keyframe(lm.host_keyframe);
    prior_used_[at(l)] = lm.has_prior() && host.affine_scale * lm.prior_depth + host.affine_shift_m > 0.0;
  }

  // Scale gauge: only when it constrains a free pose.
  const ScaleGauge& gauge = problem.scale_gauge();
  gauge_a_ = gauge_b_ = -1;
  if (K >= 2 && gauge.keyframe_a >= 0 && gauge.keyframe_a < K && gauge.keyframe_b >= 0 && gauge.keyframe_b < K &&
      gauge.keyframe_a != gauge.keyframe_b &&
      (pose_offset_[at(gauge.keyframe_a)] >= 0 || pose_offset_[at(gauge.keyframe_b)] >= 0)) {
    gauge_a_ = gauge.keyframe_a;
    gauge_b_ = gauge.keyframe_b;
    const Vec3 baseline = camera_centre(state_.T_cam_world[at(gauge_b_)]) - camera_centre(state_.T_cam_world[at(gauge_a_)]);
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
  }
  for (int l = 0; l < problem.num_landmarks(); ++l) state->inv_depth_per_m[at(l)] = problem.landmark(l).inv_depth_per_m;
}

void BundleAdjuster::prior_deltas(const WindowState& state) {
  const MarginalPrior& prior = problem_->marginal_prior();
  MarginalPrior::Vector delta = MarginalPrior::Vector::Zero();
  for (int b = 0; b < prior.num_blocks; ++b) {
    const SE3 E = state.T_cam_world[at(prior.keyframe[at(b)])] * prior.T_cam_world_lin[at(b)].inverse();
    prior_delta_[at(b)] = se3_log(E);
    prior_J_[at(b)] = se3_left_jacobian_inverse(prior_delta_[at(b)]);
    delta.segment<kPoseDof>(kPoseDof * b) = prior_delta_[at(b)];
  }
  // Fixed sizes (the unused tail of H and b is zero): no temporaries on the heap.
  prior_grad_ = prior.b + prior.H * delta;
  prior_cost_ = prior.b.dot(delta) + prior_grad_.dot(delta);  // 2 b^T d + d^T H d
}

void BundleAdjuster::compute_relative_poses(const WindowState& state) {
  const int K = problem_->num_keyframes();
  for (int h = 0; h < K; ++h) {
    const SE3 T_world_host = state.T_cam_world[at(h)].inverse();
    for (int t = 0; t < K; ++t) T_target_host_[at(t * kMaxWindowKeyframes + h)] = state.T_cam_world[at(t)] * T_world_host;
  }
}

double BundleAdjuster::evaluate_cost(const WindowState& state) {
  const BundleProblem& p = *problem_;
  compute_relative_poses(state);
  const HuberLoss huber(options_.huber_delta_norm);
  double cost = 0.0;
  for (int l = 0; l < p.num_landmarks(); ++l) {
    const BundleLandmark& lm = p.landmark(l);
    const double inv_depth = state.inv_depth_per_m[at(l)];
    if (inv_depth < 0.0) return kInfinity;
    const int h = lm.host_keyframe;
    for (int i = landmark_obs_begin_[at(l)]; i < landmark_obs_begin_[at(l + 1)]; ++i) {
      const int o = obs_by_landmark_[at(i)];
      if (!obs_used_[at(o)]) continue;
      const BundleObservation& ob = p.observation(o);
      Vec2 r;
      if (!inverse_depth_residual(relative_pose(ob.keyframe, h), lm.xy_host, inv_depth, ob.xy, &r))
        return kInfinity;
      cost += huber.cost(r.squaredNorm());
    }
    if (prior_used_[at(l)]) {
      DepthPriorLinearization prior;
      if (!linearize_depth_prior(inv_depth, lm.prior_depth, state.affine_scale[at(h)], state.affine_shift_m[at(h)],
                                 lm.prior_weight, &prior))
        return kInfinity;
      cost += prior.residual * prior.residual;
    }
  }
  for (int e = 0; e < p.num_edges(); ++e) {
    const RelativePoseEdge& edge = p.edge(e);
    const Vec6 r = relative_pose_residual(state.T_cam_world[at(edge.keyframe_i)], state.T_cam_world[at(edge.keyframe_j)],
                                          edge.T_j_i);
    cost += r.dot(edge.information * r);
  }
  if (gauge_a_ >= 0) {
    const double d = (camera_centre(state.T_cam_world[at(gauge_b_)]) - camera_centre(state.T_cam_world[at(gauge_a_)])).norm();
    cost += options_.scale_gauge_weight * (d - gauge_distance_m_) * (d - gauge_distance_m_);
  }
  if (p.marginal_prior().num_blocks > 0) {
    prior_deltas(state);
    cost += prior_cost_;
  }
  return cost;
}

void BundleAdjuster::linearize_landmark(int l, const WindowState& state, LandmarkBlock* block) {
  const BundleProblem& p = *problem_;
  const BundleLandmark& lm = p.landmark(l);
  const HuberLoss huber(options_.huber_delta_norm);
  const int h = lm.host_keyframe;
  const int ph = pose_offset_[at(h)];
  const double inv_depth = state.inv_depth_per_m[at(l)];

  block->H_ll = 0.0;
  block->g_l = 0.0;
  std::fill(block->W.begin(), block->W.begin() + num_reduced_, 0.0);
  std::fill(block->touches_pose.begin(), block->touches_pose.end(), false);
  std::fill(block->touches_affine.begin(), block->touches_affine.end(), false);

  for (int i = landmark_obs_begin_[at(l)]; i < landmark_obs_begin_[at(l + 1)]; ++i) {
    const int o = obs_by_landmark_[at(i)];
    if (!obs_used_[at(o)]) continue;
    const BundleObservation& ob = p.observation(o);
    InverseDepthLinearization lin;
    // A used observation stays projectable: steps that break that are rejected.
    if (!linearize_inverse_depth(relative_pose(ob.keyframe, h), lm.xy_host, inv_depth, ob.xy, &lin))
      continue;
    const double w = huber.weight(lin.residual.squaredNorm());
    const int pt = pose_offset_[at(ob.keyframe)];
    block->H_ll += w * lin.J_inv_depth.squaredNorm();
    block->g_l += w * lin.J_inv_depth.dot(lin.residual);
    if (ph >= 0) {
      Eigen::Map<Vec6>(block->W.data() + ph) += w * (lin.J_host.transpose() * lin.J_inv_depth);
      block->touches_pose[at(h)] = true;
    }
    if (pt >= 0) {
      Eigen::Map<Vec6>(block->W.data() + pt) += w * (lin.J_target.transpose() * lin.J_inv_depth);
      block->touches_pose[at(ob.keyframe)] = true;
    }
    const Mat26 wJ_target = w * lin.J_target;
    if (ph >= 0) {
      const Mat26 wJ_host = w * lin.J_host;
      add_At_A_upper(H_cc_, ph, lin.J_host, wJ_host);
      g_c_.segment<6>(ph) += wJ_host.transpose() * lin.residual;
      if (pt >= 0) {
        if (ph < pt) {
          add_At_B(H_cc_, ph, pt, lin.J_host, wJ_target);
        } else {
          add_At_B(H_cc_, pt, ph, wJ_target, lin.J_host);
        }
      }
    }
    if (pt >= 0) {
      add_At_A_upper(H_cc_, pt, lin.J_target, wJ_target);
      g_c_.segment<6>(pt) += wJ_target.transpose() * lin.residual;
    }
  }

  if (prior_used_[at(l)]) {
    DepthPriorLinearization prior;
    // A used prior keeps m > 0: steps that break that are rejected.
    if (!linearize_depth_prior(inv_depth, lm.prior_depth, state.affine_scale[at(h)], state.affine_shift_m[at(h)],
                               lm.prior_weight, &prior))
      return;
    block->H_ll += prior.J_inv_depth * prior.J_inv_depth;
    block->g_l += prior.J_inv_depth * prior.residual;
    const int pa = affine_offset_[at(h)];
    if (pa >= 0) {
      Eigen::Map<Vec2>(block->W.data() + pa) += prior.J_affine * prior.J_inv_depth;
      block->touches_affine[at(h)] = true;
      H_cc_.block<2, 2>(pa, pa) += prior.J_affine * prior.J_affine.transpose();
      g_c_.segment<2>(pa) += prior.J_affine * prior.residual;
    }
  }
}

void BundleAdjuster::build_system(const WindowState& state, double lambda) {
  const BundleProblem& p = *problem_;
  const int n = num_reduced_;
  H_cc_.setZero(n, n);
  schur_.setZero(n, n);
  g_c_.setZero(n);
  g_red_.setZero(n);

  compute_relative_poses(state);
  struct Run {
    int offset, length;
  };
  std::array<Run, 2 * kMaxWindowKeyframes> runs{};
  for (int l = 0; l < p.num_landmarks(); ++l) {
    LandmarkBlock& block = landmark_blocks_[at(l)];
    linearize_landmark(l, state, &block);
    g_l_[at(l)] = block.g_l;
    if (!(block.H_ll > 0.0)) {  // unconstrained landmark: left as it is
      H_ll_damped_[at(l)] = 0.0;
      damp_l_[at(l)] = 0.0;
      continue;
    }
    damp_l_[at(l)] = lambda * std::max(block.H_ll, kMinDampingDiagonal);
    const double H_ll = block.H_ll + damp_l_[at(l)];
    H_ll_damped_[at(l)] = H_ll;
    // The touched unknowns form runs of consecutive offsets (poses and
    // affine maps of neighbouring keyframes) in increasing order: the outer product W W^T / H_ll
    // then goes run pair by run pair into the upper triangle, with
    // contiguous inner loops.
    int n_runs = 0;
    auto add_run = [&](int offset, int length) {  // adjacent runs merge
      if (n_runs > 0 && runs[at(n_runs - 1)].offset + runs[at(n_runs - 1)].length == offset) {
        runs[at(n_runs - 1)].length += length;
      } else {
        runs[at(n_runs++)] = {offset, length};
      }
    };
    for (int k = 0; k < p.num_keyframes(); ++k) {
      if (block.touches_pose[at(k)]) add_run(pose_offset_[at(k)], kPoseDof);
      if (block.touches_affine[at(k)]) add_run(affine_offset_[at(k)], kAffineDof);
    }
    const double inv_H_ll = 1.0 / H_ll;
    const double* W = block.W.data();
    for (int rb = 0; rb < n_runs; ++rb) {
      const Run& run_b = runs[at(rb)];
      for (int j = run_b.offset; j < run_b.offset + run_b.length; ++j) {
        const double wb = W[j] * inv_H_ll;
        g_red_[j] -= wb * block.g_l;
        double* column = schur_.col(j).data();
        for (int ra = 0; ra < rb; ++ra) {
          const Run& run_a = runs[at(ra)];
          for (int i = run_a.offset; i < run_a.offset + run_a.length; ++i) column[i] += W[i] * wb;
        }
        for (int i = run_b.offset; i <= j; ++i) column[i] += W[i] * wb;
      }
    }
  }

  for (int e = 0; e < p.num_edges(); ++e) {
    const RelativePoseEdge& edge = p.edge(e);
    const RelativePoseLinearization lin = linearize_relative_pose(
        state.T_cam_world[at(edge.keyframe_i)], state.T_cam_world[at(edge.keyframe_j)], edge.T_j_i);
    const int pi = pose_offset_[at(edge.keyframe_i)];
    const int pj = pose_offset_[at(edge.keyframe_j)];
    const Mat6 info_J_i = edge.information * lin.J_i;
    const Mat6 info_J_j = edge.information * lin.J_j;
    if (pi >= 0) {
      H_cc_.block<6, 6>(pi, pi) += lin.J_i.transpose() * info_J_i;
      g_c_.segment<6>(pi) += info_J_i.transpose() * lin.residual;
    }
    if (pj >= 0) {
      H_cc_.block<6, 6>(pj, pj) += lin.J_j.transpose() * info_J_j;
      g_c_.segment<6>(pj) += info_J_j.transpose() * lin.residual;
    }
    if (pi >= 0 && pj >= 0) add_upper(H_cc_, pi, pj, lin.J_i.transpose() * info_J_j);
  }

  if (gauge_a_ >= 0) {
    const Vec3 c_a = camera_centre(state.T_cam_world[at(gauge_a_)]);
    const Vec3 c_b = camera_centre(state.T_cam_world[at(gauge_b_)]);
    const double d = (c_b - c_a).norm();
    const Vec3 u = (c_b - c_a) / d;
    const double sqrt_w = std::sqrt(options_.scale_gauge_weight);
    const double r = sqrt_w * (d - gauge_distance_m_);
    // c' = c - R_world_cam rho to first order under T' = exp(xi) T.
    Vec6 J_a = Vec6::Zero(), J_b = Vec6::Zero();
    J_a.head<3>() = sqrt_w * (state.T_cam_world[at(gauge_a_)].rotation() * u);
    J_b.head<3>() = -sqrt_w * (state.T_cam_world[at(gauge_b_)].rotation() * u);
    const int pa = pose_offset_[at(gauge_a_)];
    const int pb = pose_offset_[at(gauge_b_)];
    if (pa >= 0) {
      H_cc_.block<6, 6>(pa, pa) += J_a * J_a.transpose();
      g_c_.segment<6>(pa) += J_a * r;
    }
    if (pb >= 0) {
      H_cc_.block<6, 6>(pb, pb) += J_b * J_b.transpose();
      g_c_.segment<6>(pb) += J_b * r;
    }
    if (pa >= 0 && pb >= 0) add_upper(H_cc_, pa, pb, J_a * J_b.transpose());
  }

  const MarginalPrior& prior = p.marginal_prior();
  if (prior.num_blocks > 0) {
    prior_deltas(state);
    // Offsets ascend with the keyframe index, so pa <= pb is the upper triangle.
    for (int a = 0; a < prior.num_blocks; ++a) {
      const int pa = pose_offset_[at(prior.keyframe[at(a)])];
      if (pa < 0) continue;
      g_c_.segment<6>(pa) += prior_J_[at(a)].transpose() * prior_grad_.segment<6>(kPoseDof * a);
      for (int b = 0; b < prior.num_blocks; ++b) {
        const int pb = pose_offset_[at(prior.keyframe[at(b)])];
        if (pb < pa) continue;
        H_cc_.block<6, 6>(pa, pb) +=
            prior_J_[at(a)].transpose() * prior.H.block<6, 6>(kPoseDof * a, kPoseDof * b) * prior_J_[at(b)];
      }
    }
  }

  // S = H_cc + D - schur, mirrored from the upper triangle.
  damp_c_.resize(n);
  S_.resize(n, n);
  for (int i = 0; i < n; ++i) {
    damp_c_[i] = lambda * std::max(H_cc_(i, i), kMinDampingDiagonal);
    for (int j = i; j < n; ++j) {
      const double v = H_cc_(i, j) - schur_(i, j);
      S_(i, j) = v;
      S_(j, i) = v;
    }
    S_(i, i) += damp_c_[i];
  }
  g_red_ += g_c_;
}

void BundleAdjuster::compute_trial(const WindowState& state) {
  const BundleProblem& p = *problem_;
  for (int l = 0; l < p.num_landmarks(); ++l) {
    if (!(H_ll_damped_[at(l)] > 0.0)) {
      dx_l_[at(l)] = 0.0;
      continue;
    }
    const LandmarkBlock& block = landmark_blocks_[at(l)];  // W from build_system at this state
    double coupling = 0.0;  // W^T dx_c over the touched unknowns
    for (int k = 0; k < p.num_keyframes(); ++k) {
      if (block.touches_pose[at(k)])
        coupling += Eigen::Map<const Vec6>(block.W.data() + pose_offset_[at(k)]).dot(dx_c_.segment<6>(pose_offset_[at(k)]));
      if (block.touches_affine[at(k)]) {
        const int pa = affine_offset_[at(k)];
        coupling += block.W[at(pa)] * dx_c_[pa] + block.W[at(pa + 1)] * dx_c_[pa + 1];
      }
    }
    dx_l_[at(l)] = -(g_l_[at(l)] + coupling) / H_ll_damped_[at(l)];
  }

  trial_ = state;
  for (int k = 0; k < p.num_keyframes(); ++k) {
    if (pose_offset_[at(k)] >= 0)
      trial_.T_cam_world[at(k)] = SE3::exp(dx_c_.segment<6>(pose_offset_[at(k)])) * state.T_cam_world[at(k)];
    if (affine_offset_[at(k)] >= 0) {
      trial_.affine_scale[at(k)] += dx_c_[affine_offset_[at(k)]];
      trial_.affine_shift_m[at(k)] += dx_c_[affine_offset_[at(k)] + 1];
    }
  }
  for (int l = 0; l < p.num_landmarks(); ++l) trial_.inv_depth_per_m[at(l)] += dx_l_[at(l)];
}

// Gain of the damped Gauss-Newton model for the step just solved:
// m(0) - m(dx) = -(2 g^T dx + dx^T H dx) = -g^T dx + dx^T D dx,
// using (H + D) dx = -g.
double BundleAdjuster::predicted_reduction() const {
  double g_dx = g_c_.head(num_reduced_).dot(dx_c_.head(num_reduced_));
  double dx_D_dx = 0.0;
  for (int i = 0; i < num_reduced_; ++i) dx_D_dx += damp_c_[i] * dx_c_[i] * dx_c_[i];
  for (int l = 0; l < problem_->num_landmarks(); ++l) {
    g_dx += g_l_[at(l)] * dx_l_[at(l)];
    dx_D_dx += damp_l_[at(l)] * dx_l_[at(l)] * dx_l_[at(l)];
  }
  return -g_dx + dx_D_dx;
}

int BundleAdjuster::count_inliers(const WindowState& state) {
  const BundleProblem& p = *problem_;
  compute_relative_poses(state);
  const double delta2 = options_.huber_delta_norm * options_.huber_delta_norm;
  int inliers = 0;
  for (int o = 0; o < p.num_observations(); ++o) {
    if (!obs_used_[at(o)]) continue;
    const BundleObservation& ob = p.observation(o);
    const BundleLandmark& lm = p.landmark(ob.landmark);
    Vec2 r;
    if (inverse_depth_residual(relative_pose(ob.keyframe, lm.host_keyframe), lm.xy_host, state.inv_depth_per_m[at(ob.landmark)], ob.xy, &r) &&
        r.squaredNorm() <= delta2)
      ++inliers;
  }
  return inliers;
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

BundleReport BundleAdjuster::solve(BundleProblem& problem) {
  BundleReport report;
  report.reason = prepare(problem);
  if (*report.reason != '\0') return report;
  report.ok = true;
  for (int o = 0; o < problem.num_observations(); ++o) report.valid_observations += obs_used_[at(o)];

  double cost = evaluate_cost(state_);
  report.initial_cost = cost;
  double lambda = options_.initial_lambda;
  double nu = 2.0;
  while (report.iterations < options_.max_iterations && lambda < kMaxLambda) {
    build_system(state_, lambda);
    const double max_gradient =
        std::max(num_reduced_ > 0 ? g_c_.head(num_reduced_).cwiseAbs().maxCoeff() : 0.0,
                 problem.num_landmarks() > 0
                     ? Eigen::Map<const Eigen::VectorXd>(g_l_.data(), problem.num_landmarks()).cwiseAbs().maxCoeff()
                     : 0.0);
    if (max_gradient <= options_.gradient_tolerance) {
      report.converged = true;
      break;
    }
    ++report.iterations;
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
    const double max_step =
        std::max(num_reduced_ > 0 ? dx_c_.cwiseAbs().maxCoeff() : 0.0,
                 problem.num_landmarks() > 0
                     ? Eigen::Map<const Eigen::VectorXd>(dx_l_.data(), problem.num_landmarks()).cwiseAbs().maxCoeff()
                     : 0.0);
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
      ++report.accepted_steps;
      const double previous = cost;
      cost = trial_cost;
      if (actual <= options_.function_tolerance * previous || max_step <= options_.step_tolerance) {
        report.converged = true;
        break;
      }
    } else {
      if (max_step <= options_.step_tolerance) {  // nothing left to gain
        report.converged = true;
        break;
      }
      lambda *= nu;
      nu *= 2.0;
    }
  }
  report.final_cost = cost;
  report.inlier_observations = count_inliers(state_);

  for (int k = 0; k < problem.num_keyframes(); ++k) {
    BundleKeyframe& kf = problem.keyframe(k);
    kf.T_cam_world = state_.T_cam_world[at(k)];
    kf.affine_scale = state_.affine_scale[at(k)];
    kf.affine_shift_m = state_.affine_shift_m[at(k)];
  }
  for (int l = 0; l < problem.num_landmarks(); ++l) problem.landmark(l).inv_depth_per_m = state_.inv_depth_per_m[at(l)];
  return report;
}

}  // namespace uno
