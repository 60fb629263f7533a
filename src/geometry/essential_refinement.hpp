// Refinement of a relative pose on the 5-DoF essential manifold
// (R perturbed on the right, t moved on the unit sphere), minimising the
// Sampson distances of the inliers.
#pragma once

#include <cstdint>
#include <span>

#include "geometry/essential.hpp"
#include "geometry/levenberg_marquardt.hpp"

namespace uno {

// Refines (R, t) in place over the points with mask[i] != 0; |t| stays 1.
// cauchy_scale > 0 replaces r^2 / 2 by the Cauchy loss c^2 / 2 log(1 + r^2 / c^2)
// (normalised units), so that a few outliers that slipped into the mask
// cannot drag the pose towards them; 0 is plain least squares.
LmSummary refine_essential_pose(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                std::span<const std::uint8_t> mask, PoseCandidate& pose, const LmOptions& options = {},
                                double cauchy_scale = 0);

// Two orthonormal vectors spanning the plane orthogonal to the unit vector t.
void tangent_basis(const Vec3& t, Vec3& b1, Vec3& b2);

}  // namespace uno
