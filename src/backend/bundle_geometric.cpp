// The bundle adjuster's geometric term: the normalised depth difference of
// the host's and the target's affine-corrected priors at each tracked
// observation (geometric_residual.hpp). It couples poses and (A, B) only,
// so it goes straight into the reduced camera system.
#include <cmath>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_blocks.hpp"
#include "backend/geometric_residual.hpp"
#include "pose/robust_loss.hpp"

namespace uno {

using bundle::add_upper;
using bundle::at;
using bundle::kInfinity;

namespace {

// Unknowns of one residual: host pose, host (A, B), target pose, target (A, B).
constexpr int kGeometricDof = 2 * (kPoseDof + kAffineDof);
using GeometricRow = Eigen::Matrix<double, 1, kGeometricDof>;

}  // namespace

GeometricSamples BundleAdjuster::geometric_samples(int o) const {
  const BundleObservation& ob = problem_->observation(o);
  const BundleLandmark& lm = problem_->landmark(ob.landmark);
  return {lm.xy_host, lm.prior_depth, ob.prior_depth};
}

void BundleAdjuster::select_geometric() {
  const BundleProblem& p = *problem_;
  geometric_on_ = false;
  for (int o = 0; o < p.num_observations(); ++o) {
    const BundleObservation& ob = p.observation(o);
    const int h = p.landmark(ob.landmark).host_keyframe;
    double r = 0.0;
    geometric_used_[at(o)] = obs_used_[at(o)] && ob.has_geometric() && prior_used_[at(ob.landmark)] &&
                             p.keyframe(h).has_affine && p.keyframe(ob.keyframe).has_affine &&
                             geometric_residual(state_.T_cam_world[at(ob.keyframe)] *
                                                    state_.T_cam_world[at(h)].inverse(),
                                                geometric_samples(o), state_.affine_scale[at(h)],
                                                state_.affine_shift_m[at(h)], state_.affine_scale[at(ob.keyframe)],
                                                state_.affine_shift_m[at(ob.keyframe)], &r);
    geometric_on_ = geometric_on_ || geometric_used_[at(o)];
  }
}

double BundleAdjuster::geometric_cost(const WindowState& state) const {
  const BundleProblem& p = *problem_;
  const HuberLoss huber(options_.geometric_huber_delta);
  double cost = 0.0;
  for (int o = 0; o < p.num_observations(); ++o) {
    if (!geometric_used_[at(o)]) continue;
    const BundleObservation& ob = p.observation(o);
    const int h = p.landmark(ob.landmark).host_keyframe, t = ob.keyframe;
    double r = 0.0;
    if (!geometric_residual(relative_pose(t, h), geometric_samples(o), state.affine_scale[at(h)],
                            state.affine_shift_m[at(h)], state.affine_scale[at(t)], state.affine_shift_m[at(t)], &r))
      return kInfinity;
    cost += ob.geometric_weight * huber.cost(r * r);
  }
  return cost;
}

void BundleAdjuster::add_geometric(const WindowState& state) {
  const BundleProblem& p = *problem_;
  const HuberLoss huber(options_.geometric_huber_delta);
  for (int o = 0; o < p.num_observations(); ++o) {
    if (!geometric_used_[at(o)]) continue;
    const BundleObservation& ob = p.observation(o);
    const int h = p.landmark(ob.landmark).host_keyframe, t = ob.keyframe;
    GeometricLinearization lin;
    if (!linearize_geometric(relative_pose(t, h), geometric_samples(o), state.affine_scale[at(h)],
                             state.affine_shift_m[at(h)], state.affine_scale[at(t)], state.affine_shift_m[at(t)], &lin))
      continue;  // a step that breaks it is rejected by the cost
    GeometricRow J;
    J << lin.J_host, lin.J_affine_host, lin.J_target, lin.J_affine_target;
    const double w = ob.geometric_weight * huber.weight(lin.residual * lin.residual);
    // Fixed-size products, then blocks of them: no dynamic temporaries.
    const Eigen::Matrix<double, kGeometricDof, kGeometricDof> H = w * J.transpose() * J;
    const Eigen::Matrix<double, kGeometricDof, 1> g = (w * lin.residual) * J.transpose();
    const struct {
      int offset, start, length;
    } segments[4] = {{pose_offset_[at(h)], 0, kPoseDof},
                     {affine_offset_[at(h)], kPoseDof, kAffineDof},
                     {pose_offset_[at(t)], kPoseDof + kAffineDof, kPoseDof},
                     {affine_offset_[at(t)], 2 * kPoseDof + kAffineDof, kAffineDof}};
    for (int a = 0; a < 4; ++a) {
      const auto& sa = segments[a];
      if (sa.offset < 0) continue;
      g_c_.segment(sa.offset, sa.length) += g.segment(sa.start, sa.length);
      for (int c = a; c < 4; ++c) {
        const auto& sc = segments[c];
        if (sc.offset >= 0) add_upper(H_cc_, sa.offset, sc.offset, H.block(sa.start, sc.start, sa.length, sc.length));
      }
    }
  }
}

}  // namespace uno
