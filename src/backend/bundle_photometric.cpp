// The bundle adjuster's photometric term: brightness layout, the pairs in
// use on a level, cost, linearisation with the Schur elimination of the
// points' inverse depths, and the coarse-to-fine loop.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_blocks.hpp"
#include "backend/photometric_residual.hpp"
#include "pose/robust_loss.hpp"

namespace uno {

using bundle::add_upper;
using bundle::at;
using bundle::kInfinity;

namespace {

// Unknowns one (point, target) pair touches: host pose, host brightness,
// target pose, target brightness, then the point's inverse depth.
constexpr int kPairDof = 2 * (kPoseDof + kBrightnessDof) + 1;
constexpr int kInvDepthColumn = kPairDof - 1;
using PairMatrix = Eigen::Matrix<double, kPairDof, kPairDof>;
using PairVector = Eigen::Matrix<double, kPairDof, 1>;

// DSO's gradient weight c^2 / (c^2 + |grad I|^2), c = 50 grey levels per
// level-0 pixel: a pixel on a strong edge turns a small misregistration
// into a large residual, so it counts for less than its intensity error
// says. gradient is d I / d uv_l in [0, 1] units per level-l pixel.
constexpr double kGradientWeightC = 50.0 / 255.0;

double gradient_weight(const Vec2& gradient, double level_scale) {
  const double g2 = gradient.squaredNorm() * level_scale * level_scale;  // per level-0 pixel
  return kGradientWeightC * kGradientWeightC / (kGradientWeightC * kGradientWeightC + g2);
}

// Marquardt damping floor, as for the landmarks.
constexpr double kMinDampingDiagonal = 1e-9;

struct Segment {
  int offset;  // in the reduced system, -1: held
  int start;   // in the pair's unknowns
  int length;
};

}  // namespace

void BundleAdjuster::layout_brightness(int k) {
  const BundleProblem& p = *problem_;
  if (!p.image(k).has(0)) return;
  for (int j = 0; j < k; ++j) {
    if (p.image(j).has(0)) {
      brightness_offset_[at(k)] = num_reduced_;
      num_reduced_ += kBrightnessDof;
      return;
    }
  }
  // The first keyframe with an image: its brightness is the gauge.
}

void BundleAdjuster::select_photometric(int level, bool reject_outliers) {
  const BundleProblem& p = *problem_;
  const int K = p.num_keyframes();
  level_ = level;
  level_scale_ = 1.0 / static_cast<double>(1 << level);
  compute_relative_poses(state_);
  for (int q = 0; q < p.num_photometric_points(); ++q) {
    const PhotometricPoint& point = p.photometric_point(q);
    const int h = point.host_keyframe;
    std::fill(pair_used_.begin() + q * kMaxWindowKeyframes, pair_used_.begin() + (q + 1) * kMaxWindowKeyframes, 0);
    if (!p.image(h).has(level)) continue;
    const ImageView& host = p.image(h).level[at(level)];
    const Vec2 uv = level_scale_ * point.uv_host_px;
    if (!readable(host, uv.x(), uv.y(), kPatternReachPx) ||
        !pattern_bearings(*p.camera(), point.uv_host_px, level_scale_, &pattern_xy_[at(q)]))
      continue;
    for (int i = 0; i < kPatternPixels; ++i) {
      const PatternOffset& o = kPattern[at(i)];
      host_values_[at(q)][at(i)] = sample_intensity(host, uv.x() + o.dx, uv.y() + o.dy).value;
    }
    for (int t = 0; t < K; ++t) {
      if (t == h || !p.image(t).has(level) || std::abs(t - h) > options_.photometric_max_keyframe_gap) continue;
      const ImageView& target = p.image(t).level[at(level)];
      Vec2 uv_t;
      // In the image at the start (the border is slack for the iterations).
      pair_used_[at(q * kMaxWindowKeyframes + t)] = photometric_centre(relative_pose(t, h), point.xy_host,
                                                                       state_.point_inv_depth_per_m[at(q)], *p.camera(),
                                                                       level_scale_, target, &uv_t) &&
                                                    uv_t.x() >= kPatternReachPx && uv_t.y() >= kPatternReachPx &&
                                                    uv_t.x() <= target.width - 1 - kPatternReachPx &&
                                                    uv_t.y() <= target.height - 1 - kPatternReachPx;
      const std::size_t pair = at(q * kMaxWindowKeyframes + t);
      if (!pair_used_[pair]) continue;
      PatternValues r;
      PatternGradients grad;
      const Brightness bh{state_.brightness_a[at(h)], state_.brightness_b[at(h)]};
      const Brightness bt{state_.brightness_a[at(t)], state_.brightness_b[at(t)]};
      double sum_r2 = 0.0;
      if (!photometric_residual(relative_pose(t, h), pattern_xy_[at(q)], state_.point_inv_depth_per_m[at(q)],
                                host_values_[at(q)], bh, bt, *p.camera(), level_scale_, target, &r, &grad)) {
        pair_used_[pair] = 0;
        continue;
      }
      for (int i = 0; i < kPatternPixels; ++i) {
        sum_r2 += r[at(i)] * r[at(i)];
        pair_weight_[pair][at(i)] = photometric_scale_ * options_.photometric_weight *
                                    gradient_weight(grad[at(i)], level_scale_);
      }
      const double max_r2 = options_.photometric_outlier_rms * options_.photometric_outlier_rms * kPatternPixels;
      if (reject_outliers && !(sum_r2 <= max_r2)) pair_used_[pair] = 0;
    }
  }
}

double BundleAdjuster::point_cost(int q, double inv_depth_per_m) const {
  const BundleProblem& p = *problem_;
  const PhotometricPoint& point = p.photometric_point(q);
  const HuberLoss huber(options_.photometric_huber_delta);
  const int h = point.host_keyframe;
  const Brightness host{state_.brightness_a[at(h)], state_.brightness_b[at(h)]};
  double cost = 0.0;
  int pairs = 0;
  for (int t = 0; t < p.num_keyframes(); ++t) {
    if (!pair_used_[at(q * kMaxWindowKeyframes + t)]) continue;
    const Brightness target{state_.brightness_a[at(t)], state_.brightness_b[at(t)]};
    PatternValues r;
    PatternGradients grad;
    if (!photometric_residual(relative_pose(t, h), pattern_xy_[at(q)], inv_depth_per_m, host_values_[at(q)], host,
                              target, *p.camera(), level_scale_, p.image(t).level[at(level_)], &r, &grad))
      continue;
    for (int i = 0; i < kPatternPixels; ++i)
      cost += gradient_weight(grad[at(i)], level_scale_) * huber.cost(r[at(i)] * r[at(i)]);
    ++pairs;
  }
  return pairs > 0 ? cost / pairs : kInfinity;
}

void BundleAdjuster::search_point_depths() {
  const int n = options_.photometric_depth_search_steps;
  for (int q = 0; q < problem_->num_photometric_points(); ++q) {
    const double seed = state_.point_inv_depth_per_m[at(q)];
    double best = point_cost(q, seed), best_inv_depth = seed;
    for (int i = -n; i <= n; ++i) {
      if (i == 0) continue;
      const double candidate = seed * det_exp(0.5 * std::numbers::ln2 * i);
      const double c = point_cost(q, candidate);
      if (c < best) {
        best = c;
        best_inv_depth = candidate;
      }
    }
    state_.point_inv_depth_per_m[at(q)] = best_inv_depth;
  }
}

double BundleAdjuster::photometric_cost(const WindowState& state) const {
  const BundleProblem& p = *problem_;
  const HuberLoss huber(options_.photometric_huber_delta);
  double cost = 0.0;
  for (int q = 0; q < p.num_photometric_points(); ++q) {
    const PhotometricPoint& point = p.photometric_point(q);
    const int h = point.host_keyframe;
    const double inv_depth = state.point_inv_depth_per_m[at(q)];
    if (inv_depth < 0.0) return kInfinity;
    const Brightness host{state.brightness_a[at(h)], state.brightness_b[at(h)]};
    for (int t = 0; t < p.num_keyframes(); ++t) {
      if (!pair_used_[at(q * kMaxWindowKeyframes + t)]) continue;
      const Brightness target{state.brightness_a[at(t)], state.brightness_b[at(t)]};
      PatternValues r;
      if (!photometric_residual(relative_pose(t, h), pattern_xy_[at(q)], inv_depth, host_values_[at(q)], host, target,
                                *p.camera(), level_scale_, p.image(t).level[at(level_)], &r))
        return kInfinity;
      const auto& weight = pair_weight_[at(q * kMaxWindowKeyframes + t)];
      for (int i = 0; i < kPatternPixels; ++i) cost += weight[at(i)] * huber.cost(r[at(i)] * r[at(i)]);
    }
  }
  for (int k = 0; k < p.num_keyframes(); ++k) {
    if (brightness_offset_[at(k)] < 0) continue;
    const double a = state.brightness_a[at(k)], b = state.brightness_b[at(k)];
    cost += options_.brightness_prior_weight * (a * a + b * b);
  }
  return cost;
}

void BundleAdjuster::add_photometric_point(int q, const WindowState& state, double lambda) {
  const BundleProblem& p = *problem_;
  const PhotometricPoint& point = p.photometric_point(q);
  const HuberLoss huber(options_.photometric_huber_delta);
  const int h = point.host_keyframe;
  const double inv_depth = state.point_inv_depth_per_m[at(q)];
  const Brightness host{state.brightness_a[at(h)], state.brightness_b[at(h)]};
  LandmarkBlock& block = point_blocks_[at(q)];
  block.H_ll = 0.0;
  block.g_l = 0.0;
  std::fill(block.W.begin(), block.W.begin() + num_reduced_, 0.0);
  block.touches_pose.fill(false);
  block.touches_affine.fill(false);
  block.touches_brightness.fill(false);

  for (int t = 0; t < p.num_keyframes(); ++t) {
    if (!pair_used_[at(q * kMaxWindowKeyframes + t)]) continue;
    const Brightness target{state.brightness_a[at(t)], state.brightness_b[at(t)]};
    PhotometricLinearization lin;
    // A used pair stays readable: steps that break that are rejected.
    if (!linearize_photometric(relative_pose(t, h), pattern_xy_[at(q)], inv_depth, host_values_[at(q)], host, target,
                               *p.camera(), level_scale_, p.image(t).level[at(level_)], &lin))
      continue;
    // Pixel by pixel, one row of the pair's Jacobian in pair order (upper triangle of H).
    PairMatrix H = PairMatrix::Zero();
    PairVector g = PairVector::Zero();
    for (int i = 0; i < kPatternPixels; ++i) {
      const Vec2& grad = lin.gradient[at(i)];
      PairVector j;
      j.segment<6>(0) = lin.J_uv_host[at(i)].transpose() * grad;
      j.segment<2>(6) = lin.J_brightness[at(i)].head<2>();
      j.segment<6>(8) = lin.J_uv_target[at(i)].transpose() * grad;
      j.segment<2>(14) = lin.J_brightness[at(i)].tail<2>();
      j[kInvDepthColumn] = lin.J_uv_inv_depth[at(i)].dot(grad);
      const double r = lin.residual[at(i)];
      const double w = pair_weight_[at(q * kMaxWindowKeyframes + t)][at(i)] * huber.weight(r * r);
      for (int c = 0; c < kPairDof; ++c) {
        const double wj = w * j[c];
        for (int rr = 0; rr <= c; ++rr) H(rr, c) += j[rr] * wj;
        g[c] += wj * r;
      }
    }
    H.triangularView<Eigen::StrictlyLower>() = H.transpose();
    const Segment segments[4] = {{pose_offset_[at(h)], 0, kPoseDof},
                                 {brightness_offset_[at(h)], 6, kBrightnessDof},
                                 {pose_offset_[at(t)], 8, kPoseDof},
                                 {brightness_offset_[at(t)], 14, kBrightnessDof}};
    block.H_ll += H(kInvDepthColumn, kInvDepthColumn);
    block.g_l += g(kInvDepthColumn);
    for (int a = 0; a < 4; ++a) {
      const Segment& sa = segments[a];
      if (sa.offset < 0) continue;
      g_c_.segment(sa.offset, sa.length) += g.segment(sa.start, sa.length);
      for (int i = 0; i < sa.length; ++i) block.W[at(sa.offset + i)] += H(sa.start + i, kInvDepthColumn);
      for (int c = a; c < 4; ++c) {
        const Segment& sc = segments[c];
        if (sc.offset >= 0) add_upper(H_cc_, sa.offset, sc.offset, H.block(sa.start, sc.start, sa.length, sc.length));
      }
    }
    block.touches_pose[at(h)] = block.touches_pose[at(h)] || segments[0].offset >= 0;
    block.touches_brightness[at(h)] = block.touches_brightness[at(h)] || segments[1].offset >= 0;
    block.touches_pose[at(t)] = block.touches_pose[at(t)] || segments[2].offset >= 0;
    block.touches_brightness[at(t)] = block.touches_brightness[at(t)] || segments[3].offset >= 0;
  }
  g_p_[at(q)] = block.g_l;
  if (!(block.H_ll > 0.0)) {  // seen by no target: left as it is
    H_pp_damped_[at(q)] = 0.0;
    damp_p_[at(q)] = 0.0;
    return;
  }
  damp_p_[at(q)] = lambda * std::max(block.H_ll, kMinDampingDiagonal);
  H_pp_damped_[at(q)] = block.H_ll + damp_p_[at(q)];
  eliminate_landmark(block, H_pp_damped_[at(q)]);
}

void BundleAdjuster::add_brightness_prior(const WindowState& state) {
  for (int k = 0; k < problem_->num_keyframes(); ++k) {
    const int o = brightness_offset_[at(k)];
    if (o < 0) continue;
    const double w = options_.brightness_prior_weight;
    H_cc_(o, o) += w;
    H_cc_(o + 1, o + 1) += w;
    g_c_[o] += w * state.brightness_a[at(k)];
    g_c_[o + 1] += w * state.brightness_b[at(k)];
  }
}

void BundleAdjuster::photometric_back_substitute() {
  const BundleProblem& p = *problem_;
  for (int q = 0; q < p.num_photometric_points(); ++q) {
    if (!(H_pp_damped_[at(q)] > 0.0)) {
      dx_p_[at(q)] = 0.0;
      continue;
    }
    const LandmarkBlock& block = point_blocks_[at(q)];
    double coupling = 0.0;
    for (int k = 0; k < p.num_keyframes(); ++k) {
      if (block.touches_pose[at(k)]) {
        const int o = pose_offset_[at(k)];
        coupling += Eigen::Map<const Vec6>(block.W.data() + o).dot(dx_c_.segment<6>(o));
      }
      if (block.touches_brightness[at(k)]) {
        const int o = brightness_offset_[at(k)];
        coupling += block.W[at(o)] * dx_c_[o] + block.W[at(o + 1)] * dx_c_[o + 1];
      }
    }
    dx_p_[at(q)] = -(g_p_[at(q)] + coupling) / H_pp_damped_[at(q)];
  }
}

double BundleAdjuster::photometric_predicted_gain(double* dx_D_dx) const {
  double g_dx = 0.0;
  for (int q = 0; q < problem_->num_photometric_points(); ++q) {
    g_dx += g_p_[at(q)] * dx_p_[at(q)];
    *dx_D_dx += damp_p_[at(q)] * dx_p_[at(q)] * dx_p_[at(q)];
  }
  return g_dx;
}

double BundleAdjuster::photometric_max_abs(bool gradient) const {
  double m = 0.0;
  for (int q = 0; q < problem_->num_photometric_points(); ++q)
    m = std::max(m, std::abs(gradient ? g_p_[at(q)] : dx_p_[at(q)]));
  return m;
}

double BundleAdjuster::solve_photometric_levels(BundleReport* report) {
  start_state_ = state_;
  const int max_iterations = options_.max_iterations;
  double cost = kInfinity;
  const int top = options_.photometric_levels - 1;
  // The depths start from the nearest landmark's: searched first on the
  // coarsest level (poses held), then outliers are judged at each level.
  photometric_scale_ = 1.0;
  select_photometric(top, /*reject_outliers=*/false);
  search_point_depths();
  photometric_scale_ = photometric_balance();
  report->photometric_balance = photometric_scale_;
  for (int level = top; level >= 0; --level) {
    select_photometric(level, /*reject_outliers=*/true);
    BundleReport level_report;
    options_.max_iterations = level > 0 ? std::min(max_iterations, options_.photometric_coarse_iterations)
                                        : max_iterations;
    cost = iterate(evaluate_cost(state_), &level_report);
    report->iterations += level_report.iterations;
    report->accepted_steps += level_report.accepted_steps;
    report->converged = level_report.converged;
  }
  options_.max_iterations = max_iterations;
  // Level 0's cost of the start, with the pairs level 0 uses.
  report->initial_cost = evaluate_cost(start_state_);
  if (!(cost <= report->initial_cost)) {  // the coarse levels led astray: keep the start
    state_ = start_state_;
    cost = report->initial_cost;
  }
  for (int q = 0; q < problem_->num_photometric_points(); ++q) {
    int pairs = 0;
    for (int t = 0; t < problem_->num_keyframes(); ++t) pairs += pair_used_[at(q * kMaxWindowKeyframes + t)];
    report->photometric_points += pairs > 0;
    report->photometric_residuals += pairs;
  }
  return cost;
}

}  // namespace uno
