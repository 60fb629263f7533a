// The learned depth prior: a small encoder-decoder (keyframes only) from the
// grey frame downsampled to the depth input (input_geometry.hpp) to an
// affine-invariant inverse depth at half the depth input's resolution
// (metric depth = 1 / (A * out + B), A and B fitted per keyframe).
#pragma once

#include <cstdint>

#include "nn/networks/network_spec.hpp"

namespace uno::nn::networks {

inline constexpr std::int32_t kDepthInputMultiple = 8;  // three stride-2 levels, decoded back up twice

// What the output means, for every trainer and the runtime: depth in the
// prior's own units = 1 / (min + (max - min) * sigmoid(out)), monodepth2's
// disparity range (0.1 to 100 units). The runtime fits depth_m = A * that + B.
inline constexpr double kDepthPriorMinDisparity = 1.0 / 100.0;
inline constexpr double kDepthPriorMaxDisparity = 1.0 / 0.1;

// Input 0: height x width x 1 (multiples of kDepthInputMultiple); output 0: height/2 x width/2 x 1.
NetworkSpec depth_prior_spec(std::int32_t height, std::int32_t width);

}  // namespace uno::nn::networks
