// The bundle adjuster's damped normal equations: per-landmark linearisation,
// the Schur complement of the inverse depths, the pose-only terms (edges,
// scale gauge, marginal prior), and the back-substitution of a solved step.
#include <algorithm>
#include <array>
#include <cmath>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_blocks.hpp"
#include "backend/depth_prior_residual.hpp"
#include "backend/inverse_depth_reprojection.hpp"
#include "backend/relative_pose_residual.hpp"
#include "pose/robust_loss.hpp"

namespace uno {

using bundle::add_At_A_upper;
using bundle::add_At_B;
using bundle::add_upper;
using bundle::at;
using bundle::camera_centre;

namespace {

// Marquardt damping scales the diagonal; this floor keeps unknowns that the
// data barely constrain (e.g. an affine map with few priors) damped too.
constexpr double kMinDampingDiagonal = 1e-9;

}  // namespace

void BundleAdjuster::add_camera_blocks(const Mat26& J_host, const Mat26& J_target, const Vec2& residual, double w,
                                       int ph, int pt) {
  const Mat26 wJ_target = w * J_target;
  if (ph >= 0) {
    const Mat26 wJ_host = w * J_host;
    add_At_A_upper(H_cc_, ph, J_host, wJ_host);
    g_c_.segment<6>(ph) += wJ_host.transpose() * residual;
    if (pt >= 0) {
      if (ph < pt) {
        add_At_B(H_cc_, ph, pt, J_host, wJ_target);
      } else {
        add_At_B(H_cc_, pt, ph, wJ_target, J_host);
      }
    }
  }
  if (pt >= 0) {
    add_At_A_upper(H_cc_, pt, J_target, wJ_target);
    g_c_.segment<6>(pt) += wJ_target.transpose() * residual;
  }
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
    if (!linearize_inverse_depth(relative_pose(ob.keyframe, h), lm.xy_host, inv_depth, ob.xy, &lin)) continue;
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
    add_camera_blocks(lin.J_host, lin.J_target, lin.residual, w, ph, pt);
  }
  if (prior_used_[at(l)]) add_depth_prior(l, state, block);
}

void BundleAdjuster::add_depth_prior(int l, const WindowState& state, LandmarkBlock* block) {
  const BundleLandmark& lm = problem_->landmark(l);
  const int h = lm.host_keyframe;
  DepthPriorLinearization prior;
  // A used prior keeps m > 0: steps that break that are rejected.
  if (!linearize_depth_prior(state.inv_depth_per_m[at(l)], lm.prior_depth, state.affine_scale[at(h)],
                             state.affine_shift_m[at(h)], lm.prior_weight, &prior))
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

void BundleAdjuster::add_landmark(int l, const WindowState& state, double lambda) {
  LandmarkBlock& block = landmark_blocks_[at(l)];
  linearize_landmark(l, state, &block);
  g_l_[at(l)] = block.g_l;
  if (!(block.H_ll > 0.0)) {  // unconstrained landmark: left as it is
    H_ll_damped_[at(l)] = 0.0;
    damp_l_[at(l)] = 0.0;
    return;
  }
  damp_l_[at(l)] = lambda * std::max(block.H_ll, kMinDampingDiagonal);
  H_ll_damped_[at(l)] = block.H_ll + damp_l_[at(l)];
  eliminate_landmark(block, H_ll_damped_[at(l)]);
}

void BundleAdjuster::eliminate_landmark(const LandmarkBlock& block, double H_ll) {
  struct Run {
    int offset, length;
  };
  std::array<Run, 2 * kMaxWindowKeyframes> runs{};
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
  for (int k = 0; k < problem_->num_keyframes(); ++k) {
    if (block.touches_pose[at(k)]) add_run(pose_offset_[at(k)], kPoseDof);
    if (block.touches_affine[at(k)]) add_run(affine_offset_[at(k)], kAffineDof);
    if (block.touches_brightness[at(k)]) add_run(brightness_offset_[at(k)], kBrightnessDof);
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

void BundleAdjuster::add_edges(const WindowState& state) {
  const BundleProblem& p = *problem_;
  for (int e = 0; e < p.num_edges(); ++e) {
    const RelativePoseEdge& edge = p.edge(e);
    const RelativePoseLinearization lin = linearize_relative_pose(state.T_cam_world[at(edge.keyframe_i)],
                                                                  state.T_cam_world[at(edge.keyframe_j)], edge.T_j_i);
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
}

void BundleAdjuster::add_scale_gauge(const WindowState& state) {
  if (gauge_a_ < 0) return;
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

void BundleAdjuster::add_marginal_prior(const WindowState& state) {
  const MarginalPrior& prior = problem_->marginal_prior();
  if (prior.num_blocks <= 0) return;
  prior_deltas(state);
  // Offsets ascend with the keyframe index, so pa <= pb is the upper triangle.
  for (int a = 0; a < prior.num_blocks; ++a) {
    const int pa = pose_offset_[at(prior.keyframe[at(a)])];
    if (pa < 0) continue;
    g_c_.segment<6>(pa) += prior_J_[at(a)].transpose() * prior_grad_.segment<6>(kPoseDof * a);
    for (int b = 0; b < prior.num_blocks; ++b) {
      const int pb = pose_offset_[at(prior.keyframe[at(b)])];
      if (pb < pa) continue;
      H_cc_.block<6, 6>(pa, pb) += prior_J_[at(a)].transpose() * prior.H.block<6, 6>(kPoseDof * a, kPoseDof * b) *
                                   prior_J_[at(b)];
    }
  }
}

void BundleAdjuster::build_system(const WindowState& state, double lambda) {
  const int n = num_reduced_;
  H_cc_.setZero(n, n);
  schur_.setZero(n, n);
  g_c_.setZero(n);
  g_red_.setZero(n);

  compute_relative_poses(state);
  for (int l = 0; l < problem_->num_landmarks(); ++l) add_landmark(l, state, lambda);
  add_edges(state);
  add_scale_gauge(state);
  add_marginal_prior(state);
  if (geometric_on_) add_geometric(state);
  if (photometric_on_) {
    for (int p = 0; p < problem_->num_photometric_points(); ++p) add_photometric_point(p, state, lambda);
    add_brightness_prior(state);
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
    double coupling = 0.0;                                 // W^T dx_c over the touched unknowns
    for (int k = 0; k < p.num_keyframes(); ++k) {
      if (block.touches_pose[at(k)])
        coupling +=
            Eigen::Map<const Vec6>(block.W.data() + pose_offset_[at(k)]).dot(dx_c_.segment<6>(pose_offset_[at(k)]));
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
    if (brightness_offset_[at(k)] >= 0) {
      trial_.brightness_a[at(k)] += dx_c_[brightness_offset_[at(k)]];
      trial_.brightness_b[at(k)] += dx_c_[brightness_offset_[at(k)] + 1];
    }
  }
  for (int l = 0; l < p.num_landmarks(); ++l) trial_.inv_depth_per_m[at(l)] += dx_l_[at(l)];
  if (!photometric_on_) return;
  photometric_back_substitute();
  for (int q = 0; q < p.num_photometric_points(); ++q) trial_.point_inv_depth_per_m[at(q)] += dx_p_[at(q)];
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
  if (photometric_on_) g_dx += photometric_predicted_gain(&dx_D_dx);
  return -g_dx + dx_D_dx;
}

}  // namespace uno
