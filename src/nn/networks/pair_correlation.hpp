// The pair network: the local correlation volume of two frames' feature
// maps, computed once per pair and read by the gate and the learned experts.
// No weights; the model file only fixes the volume's quantisation.
#pragma once

#include <cstdint>

#include "nn/networks/network_spec.hpp"

namespace uno::nn::networks {

inline constexpr std::int32_t kCorrelationDisplacement = 3;  // +-3 cells = +-24 input px
inline constexpr std::int32_t kCorrelationChannels = (2 * kCorrelationDisplacement + 1) *
                                                     (2 * kCorrelationDisplacement + 1);

// Inputs 0, 1: the older and the newer frame's features (h x w x kFeatureChannels); output 0: the volume.
NetworkSpec pair_correlation_spec(std::int32_t feature_h, std::int32_t feature_w);

}  // namespace uno::nn::networks
