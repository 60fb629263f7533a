// The gate Theta: per kept pair, N + 1 logits over the experts (0 the
// geometric one, 1 .. N the learned ones) from the pair's correlation
// volume, the GRU state and the geometric expert's own confidence. Run time
// takes the hard argmax (the Gumbel-Softmax's noise-free limit).
#pragma once

#include <cstdint>

#include "nn/networks/network_spec.hpp"

namespace uno::nn::networks {

// The geometric expert's confidence as the gate reads it (gate_runner.hpp encodes it).
inline constexpr std::int32_t kGeometricFeatures = 4;  // inliers / 100, inlier ratio, parallax px / 10, essential?

inline constexpr std::int32_t kGateVolumeInput = 0;
inline constexpr std::int32_t kGateStateInput = 1;
inline constexpr std::int32_t kGateGeometricInput = 2;

NetworkSpec gate_spec(std::int32_t learned_experts, std::int32_t feature_h, std::int32_t feature_w);

}  // namespace uno::nn::networks
