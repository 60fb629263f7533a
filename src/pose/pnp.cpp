#include "pose/pnp.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/det_math.hpp"
#include "core/prng.hpp"
#include "geometry/ransac.hpp"
#include "pose/p3p.hpp"
#include "pose/point_set_geometry.hpp"
#include "pose/reprojection_jacobian.hpp"

namespace uno {
namespace {

// Refine / re-classify rounds; the inlier set normally settles in two.
constexpr int kMaxReclassifyRounds = 4;
// Points per P3P hypothesis.
constexpr int kP3pSampleSize = 3;

PnpResult failure(const char* reason, std::span<std::uint8_t> inlier_mask) {
  std::fill(inlier_mask.begin(), inlier_mask.end(), std::uint8_t{0});
  PnpResult r;
  r.reason = reason;
  return r;
}

// Three distinct indices in [0, n), uniformly, with a fixed number of draws.
void sample_three(Prng& prng, std::uint32_t n, std::uint32_t (&idx)[3]) {
  idx[0] = prng.uniform(n);
  idx[1] = prng.uniform(n - 1);
  if (idx[1] >= idx[0]) ++idx[1];
  idx[2] = prng.uniform(n - 2);
  const std::uint32_t lo = std::min(idx[0], idx[1]), hi = std::max(idx[0], idx[1]);
  if (idx[2] >= lo) ++idx[2];
  if (idx[2] >= hi) ++idx[2];
}

bool inputs_finite(std::span<const Vec3> p_world, std::span<const Vec2> xy) {
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    if (!p_world[i].allFinite() || !xy[i].allFinite()) return false;
  }
  return true;
}

}  // namespace

Status PnpSolver::configure(int max_points, const PnpParams& params) {
  if (max_points < kMinPnpPoints || max_points > kMaxPnpPoints) {
    return usage_error("pnp: max_points must be in [" + std::to_string(kMinPnpPoints) + ", " +
                       std::to_string(kMaxPnpPoints) + "], got " + std::to_string(max_points));
  }
  if (!(params.inlier_threshold_norm > 0.0) || !std::isfinite(params.inlier_threshold_norm)) {
    return usage_error("pnp: inlier_threshold_norm must be a positive number");
  }
  if (!(params.huber_delta_norm >= 0.0) || !std::isfinite(params.huber_delta_norm)) {
    return usage_error("pnp: huber_delta_norm must be >= 0 (0: the inlier threshold)");
  }
  if (params.max_iterations < 1) return usage_error("pnp: max_iterations must be >= 1");
  if (!(params.confidence > 0.0 && params.confidence < 1.0)) return usage_error("pnp: confidence must be in (0, 1)");
  if (params.min_inliers < kMinPnpPoints || params.min_inliers > max_points) {
    return usage_error("pnp: min_inliers must be in [" + std::to_string(kMinPnpPoints) + ", max_points]");
  }
  params_ = params;
  max_points_ = max_points;
  active_mask_.assign(static_cast<std::size_t>(max_points), 0);
  next_mask_.assign(static_cast<std::size_t>(max_points), 0);
  return ok_status();
}

const char* PnpSolver::check_input(std::span<const Vec3> p_world, std::span<const Vec2> xy,
                                   std::span<std::uint8_t> inlier_mask) const {
  if (max_points_ == 0) return "solver not configured";
  if (p_world.size() != xy.size()) return "p_world and xy differ in length";
  if (p_world.size() > static_cast<std::size_t>(max_points_)) return "more points than the configured capacity";
  if (inlier_mask.size() < p_world.size()) return "inlier_mask shorter than the point set";
  if (p_world.size() < static_cast<std::size_t>(kMinPnpPoints)) return "fewer than 4 points";
  if (!inputs_finite(p_world, xy)) return "non-finite input point";
  return nullptr;
}

double PnpSolver::score(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T, double cost_bound,
                        int* inliers) const {
  const double thr2 = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  double cost = 0.0;
  int count = 0;
  for (std::size_t i = 0; i < p_world.size() && cost < cost_bound; ++i) {
    const Vec3 p_cam = T * p_world[i];
    const double e2 = is_projectable(p_cam) ? (project_normalized(p_cam) - xy[i]).squaredNorm() : thr2;
    if (e2 < thr2) {
      cost += e2;
      ++count;
    } else {
      cost += thr2;
    }
  }
  *inliers = count;
  return cost;
}

int PnpSolver::classify(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T,
                        std::span<std::uint8_t> mask) const {
  const double thr2 = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  int count = 0;
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    const Vec3 p_cam = T * p_world[i];
    const bool inlier = is_projectable(p_cam) && (project_normalized(p_cam) - xy[i]).squaredNorm() < thr2;
    mask[i] = inlier ? 1 : 0;
    count += inlier ? 1 : 0;
  }
  return count;
}

PnpResult PnpSolver::refine_from_mask(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T_init,
                                      std::span<std::uint8_t> inlier_mask) {
  const std::size_t n = p_world.size();
  // Spans are re-made after every swap: the buffers trade places.
  const auto active = [&] { return std::span<const std::uint8_t>(active_mask_.data(), n); };
  const double huber_delta_norm = params_.huber_delta_norm > 0.0 ? params_.huber_delta_norm : params_.inlier_threshold_norm;
  const RefineOptions options{.huber_delta_norm = huber_delta_norm};
  PnpResult result;
  SE3 T = T_init;
  const auto refine_active = [&]() -> const char* {
    const RefineSummary s = refine_pose(p_world, xy, active(), T, options);
    result.refine_iterations += s.iterations;
    T = s.T_cam_world;
    return s.ok ? nullptr : s.reason;
  };

  bool settled = false;
  for (int round = 0; round < kMaxReclassifyRounds && !settled; ++round) {
    if (const char* reason = refine_active()) return failure(reason, inlier_mask);
    const int inliers = classify(p_world, xy, T, std::span<std::uint8_t>(next_mask_.data(), n));
    if (inliers < params_.min_inliers) return failure("too few inliers after refinement", inlier_mask);
    settled = std::equal(active().begin(), active().end(), next_mask_.begin());
    if (!settled) active_mask_.swap(next_mask_);  // swaps buffers, no allocation
  }
  // A borderline point can flip in and out from round to round; the pose
  // reported is then the optimum for the last classification, so the pose
  // and the mask returned always belong together.
  if (!settled) {
    if (const char* reason = refine_active()) return failure(reason, inlier_mask);
  }
  const std::span<std::uint8_t> final_mask(active_mask_.data(), n);
  if (points_collinear(p_world, final_mask)) return failure("inlier points are collinear", inlier_mask);

  int inliers = 0;
  double sum_e2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (final_mask[i] == 0) continue;
    const Vec3 p_cam = T * p_world[i];
    if (!is_projectable(p_cam)) return failure("inlier behind the camera after refinement", inlier_mask);
    sum_e2 += (project_normalized(p_cam) - xy[i]).squaredNorm();
    ++inliers;
  }
  if (inliers < params_.min_inliers) return failure("too few inliers after refinement", inlier_mask);
  std::copy(final_mask.begin(), final_mask.end(), inlier_mask.begin());
  std::fill(inlier_mask.begin() + static_cast<std::ptrdiff_t>(n), inlier_mask.end(), std::uint8_t{0});
  result.ok = true;
  result.T_cam_world = T;
  result.inliers = inliers;
  result.rmse_norm = std::sqrt(sum_e2 / inliers);
  return result;
}

PnpResult PnpSolver::solve(std::span<const Vec3> p_world, std::span<const Vec2> xy, std::uint64_t seed,
                           std::span<std::uint8_t> inlier_mask) {
  if (const char* reason = check_input(p_world, xy, inlier_mask)) return failure(reason, inlier_mask);
  if (points_collinear(p_world, {})) return failure("points are collinear", inlier_mask);

  const auto n = static_cast<std::uint32_t>(p_world.size());
  const double thr2 = params_.inlier_threshold_norm * params_.inlier_threshold_norm;
  Prng prng(seed);
  double best_cost = thr2 * n;  // the cost of calling every point an outlier
  int best_inliers = 0;
  SE3 best_T;
  RansacParams ransac;
  ransac.max_iterations = params_.max_iterations;
  ransac.min_iterations = 1;  // P3P: stop as soon as the bound says so
  ransac.confidence = params_.confidence;
  int needed = params_.max_iterations;
  int iterations = 0;
  for (; iterations < needed; ++iterations) {
    std::uint32_t idx[3];
    sample_three(prng, n, idx);
    const Vec3 p_sample[3] = {p_world[idx[0]], p_world[idx[1]], p_world[idx[2]]};
    const Vec3 bearings[3] = {xy[idx[0]].homogeneous(), xy[idx[1]].homogeneous(), xy[idx[2]].homogeneous()};
    SE3 candidates[kMaxP3pSolutions];
    const int n_candidates = solve_p3p(p_sample, bearings, candidates);
    for (int c = 0; c < n_candidates; ++c) {
      int inliers = 0;
      const double cost = score(p_world, xy, candidates[c], best_cost, &inliers);
      if (cost < best_cost) {
        best_cost = cost;
        best_inliers = inliers;
        best_T = candidates[c];
        needed = adaptive_iterations(static_cast<double>(best_inliers) / n, kP3pSampleSize, ransac);
      }
    }
  }
  if (best_inliers < params_.min_inliers) {
    PnpResult r = failure(best_inliers == 0 ? "no valid P3P hypothesis" : "too few RANSAC inliers", inlier_mask);
    r.ransac_iterations = iterations;
    return r;
  }
  classify(p_world, xy, best_T, std::span<std::uint8_t>(active_mask_.data(), n));
  PnpResult r = refine_from_mask(p_world, xy, best_T, inlier_mask);
  r.ransac_iterations = iterations;
  return r;
}

PnpResult PnpSolver::refine(std::span<const Vec3> p_world, std::span<const Vec2> xy, const SE3& T_cam_world_init,
                            std::span<std::uint8_t> inlier_mask) {
  if (const char* reason = check_input(p_world, xy, inlier_mask)) return failure(reason, inlier_mask);
  if (points_collinear(p_world, {})) return failure("points are collinear", inlier_mask);
  std::fill(active_mask_.begin(), active_mask_.begin() + static_cast<std::ptrdiff_t>(p_world.size()), std::uint8_t{1});
  return refine_from_mask(p_world, xy, T_cam_world_init, inlier_mask);
}

}  // namespace uno
