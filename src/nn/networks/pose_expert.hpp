// A learned pose expert: the pair's correlation volume -> the relative pose
// candidate [R, s * t_norm] as 7 numbers: axis-angle rotation (rad, 3), a
// translation direction (3, normalised at run time) and log s (1). About
// 36k parameters; the grid pool makes the weights independent of the input
// aspect while keeping where in the image the flow is (expansion, shear).
#pragma once

#include <cstdint>

#include "nn/networks/network_spec.hpp"

namespace uno::nn::networks {

inline constexpr std::int32_t kPoseOutputs = 7;  // rx, ry, rz, tx, ty, tz, log_scale
inline constexpr std::int32_t kPoseRotation = 0;
inline constexpr std::int32_t kPoseTranslation = 3;
inline constexpr std::int32_t kPoseLogScale = 6;
inline constexpr std::int32_t kMaxLearnedExperts = 8;
inline constexpr std::int32_t kDefaultLearnedExperts = 5;

// The network name of learned expert k in 1 .. kMaxLearnedExperts ("expert1" ...), "" otherwise.
const char* expert_name(std::int32_t k);

// Input 0: the correlation volume (feature_h x feature_w x kCorrelationChannels); output 0: 1 x 1 x 7.
NetworkSpec pose_expert_spec(std::int32_t k, std::int32_t feature_h, std::int32_t feature_w);

}  // namespace uno::nn::networks
