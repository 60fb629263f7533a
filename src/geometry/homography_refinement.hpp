// Refinement of a homography by Levenberg-Marquardt on the symmetric
// transfer error of the inliers; H is kept at unit Frobenius norm and moved
// in the 8-dimensional tangent space of that sphere.
#pragma once

#include <cstdint>
#include <span>

#include "geometry/levenberg_marquardt.hpp"
#include "uno/se3.hpp"

namespace uno {

// cauchy_scale > 0 applies the Cauchy loss to each point's squared
// symmetric transfer error (normalised units), as in refine_essential_pose.
LmSummary refine_homography(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                            std::span<const std::uint8_t> mask, Mat3& H, const LmOptions& options = {},
                            double cauchy_scale = 0);

}  // namespace uno
