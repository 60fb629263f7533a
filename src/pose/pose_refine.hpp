// Motion-only pose refinement: Levenberg-Marquardt on the Huber-robustified
// normalised reprojection error over the points selected by a mask, with
// the pose updated by left perturbation (T' = exp(xi) * T). Allocation-free.
#pragma once

#include <cstdint>
#include <span>

#include "uno/se3.hpp"

namespace uno {

constexpr int kMaxRefineIterations = 30;

struct RefineOptions {
  double huber_delta_norm = 0.0;  // Huber threshold on |r| (normalised units), > 0
  int max_iterations = kMaxRefineIterations;
};

struct RefineSummary {
  bool ok = false;
  const char* reason = "";
  SE3 T_cam_world;
  int iterations = 0;
  int used_points = 0;      // selected points in front of the camera at the end
  double robust_cost = 0;   // sum of Huber costs at the end
  bool converged = false;   // a convergence criterion fired (not just the iteration cap)
};

// p_world, xy and use_mask have the same length; use_mask[i] != 0 selects
// point i. Fails (ok = false, reason set) when fewer than three selected
// points are in front of the camera or the normal equations are singular.
RefineSummary refine_pose(std::span<const Vec3> p_world, std::span<const Vec2> xy,
                          std::span<const std::uint8_t> use_mask, const SE3& T_cam_world_init,
                          const RefineOptions& options);

}  // namespace uno
