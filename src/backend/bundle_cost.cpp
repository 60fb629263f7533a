// The bundle adjuster's cost at a state: the terms of the header's sum, and
// the inlier count of the report.
#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_blocks.hpp"
#include "backend/depth_prior_residual.hpp"
#include "backend/inverse_depth_reprojection.hpp"
#include "backend/relative_pose_residual.hpp"
#include "backend/se3_tangent.hpp"
#include "pose/robust_loss.hpp"

namespace uno {

using bundle::at;
using bundle::camera_centre;
using bundle::kInfinity;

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
    for (int t = 0; t < K; ++t)
      T_target_host_[at(t * kMaxWindowKeyframes + h)] = state.T_cam_world[at(t)] * T_world_host;
  }
}

double BundleAdjuster::evaluate_cost(const WindowState& state) {
  const BundleProblem& p = *problem_;
  compute_relative_poses(state);
  const HuberLoss huber(options_.huber_delta_norm);
  // cost sums in the order it always has; terms_ splits it for the report.
  double cost = 0.0;
  terms_ = BundleTermCosts{};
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
      if (!inverse_depth_residual(relative_pose(ob.keyframe, h), lm.xy_host, inv_depth, ob.xy, &r)) return kInfinity;
      const double c = huber.cost(r.squaredNorm());
      cost += c;
      terms_.reprojection += c;
    }
    if (prior_used_[at(l)]) {
      DepthPriorLinearization prior;
      if (!linearize_depth_prior(inv_depth, lm.prior_depth, state.affine_scale[at(h)], state.affine_shift_m[at(h)],
                                 lm.prior_weight, &prior))
        return kInfinity;
      cost += prior.residual * prior.residual;
      terms_.depth_prior += prior.residual * prior.residual;
    }
  }
  const double data_cost = cost;
  for (int e = 0; e < p.num_edges(); ++e) {
    const RelativePoseEdge& edge = p.edge(e);
    const Vec6 r = relative_pose_residual(state.T_cam_world[at(edge.keyframe_i)],
                                          state.T_cam_world[at(edge.keyframe_j)], edge.T_j_i);
    cost += r.dot(edge.information * r);
  }
  if (gauge_a_ >= 0) {
    const double d =
        (camera_centre(state.T_cam_world[at(gauge_b_)]) - camera_centre(state.T_cam_world[at(gauge_a_)])).norm();
    cost += options_.scale_gauge_weight * (d - gauge_distance_m_) * (d - gauge_distance_m_);
  }
  if (p.marginal_prior().num_blocks > 0) {
    prior_deltas(state);
    cost += prior_cost_;
  }
  terms_.other = cost - data_cost;
  if (geometric_on_) {
    terms_.geometric = geometric_cost(state);
    cost += terms_.geometric;
  }
  if (photometric_on_) {
    terms_.photometric = photometric_cost(state);
    cost += terms_.photometric;
  }
  return cost;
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
    if (inverse_depth_residual(relative_pose(ob.keyframe, lm.host_keyframe), lm.xy_host,
                               state.inv_depth_per_m[at(ob.landmark)], ob.xy, &r) &&
        r.squaredNorm() <= delta2)
      ++inliers;
  }
  return inliers;
}

}  // namespace uno
