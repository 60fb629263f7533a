// A learned pose expert: the pair's correlation volume -> the relative pose
// candidate [R, s * t_norm] as 7 raw numbers: axis-angle rotation (3, in
// kPoseRotationUnitRad), a translation direction (3, normalised at run time)
// and log s (1, from kPoseLogScaleOffset). About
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

// The output convention. All seven outputs share one int8 quantisation, so
// they must span similar ranges: with rotations in radians and log s near
// log(0.01), log s set the range and one int8 step was about 1 degree.
// Rotations are therefore in hundredths of a radian, log s is relative to
// log(0.01) (monodepth2's pose scale), and training holds the raw
// direction's norm near kPoseDirectionNorm (only its direction is used).
inline constexpr double kPoseRotationUnitRad = 0.01;
inline constexpr double kPoseLogScaleOffset = -4.6;
inline constexpr double kPoseDirectionNorm = 4.0;

constexpr double pose_rotation_rad(double raw) { return raw * kPoseRotationUnitRad; }
constexpr double pose_log_scale(double raw) { return raw + kPoseLogScaleOffset; }
inline constexpr std::int32_t kDefaultLearnedExperts = 5;

// The network name of learned expert k in 1 .. kMaxLearnedExperts ("expert1" ...), "" otherwise.
const char* expert_name(std::int32_t k);

// Input 0: the correlation volume (feature_h x feature_w x kCorrelationChannels); output 0: 1 x 1 x 7.
NetworkSpec pose_expert_spec(std::int32_t k, std::int32_t feature_h, std::int32_t feature_w);

}  // namespace uno::nn::networks
