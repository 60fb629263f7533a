// The sparse inter-frame graph Phi: one keep logit per pair (i, j) of the
// window from the correlation of the two frames' grid descriptors and the
// GRU state. Kept when the logit is > 0 (the noise-free limit).
#pragma once

#include <cstdint>

#include "nn/networks/network_spec.hpp"

namespace uno::nn::networks {

inline constexpr std::int32_t kDescriptorDisplacement = 1;  // +-1 grid cell

// Inputs: descriptor_i, descriptor_j (kDescriptorRows x kDescriptorCols x kFeatureChannels), the state; output: 1
// logit.
NetworkSpec graph_scorer_spec();

}  // namespace uno::nn::networks
