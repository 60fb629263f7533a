// The frame encoder: a small CNN on the downsampled grey frame (input
// geometry: input_geometry.hpp) gives a feature map at 1/8 resolution (the
// pairs' correlation volumes are taken on it) and a 3 x 4 grid descriptor
// (the graph scorer correlates two of them); an embedding of the
// descriptor drives a GRU cell, H_t = GRU(X_t, H_{t-1}).
#pragma once

#include <cstdint>

#include "nn/networks/network_spec.hpp"

namespace uno::nn::networks {

inline constexpr std::int32_t kFeatureStride = 8;  // input px per feature cell
inline constexpr std::int32_t kFeatureChannels = 32;
inline constexpr std::int32_t kDescriptorRows = 3;
inline constexpr std::int32_t kDescriptorCols = 4;
inline constexpr std::int32_t kDescriptorEmbedding = 64;
inline constexpr std::int32_t kGruUnits = 32;

// Tensor order of the encoder's graph (the runtime and the trainer rely on it).
inline constexpr std::int32_t kEncoderImageInput = 0;
inline constexpr std::int32_t kEncoderStateInput = 1;
inline constexpr std::int32_t kEncoderFeatureOutput = 0;     // output list index: h/8 x w/8 x 32
inline constexpr std::int32_t kEncoderDescriptorOutput = 1;  // 3 x 4 x 32
inline constexpr std::int32_t kEncoderStateOutput = 2;       // 1 x 1 x kGruUnits

// image: the encoder input's height x width (multiples of kFeatureStride), 1 channel.
NetworkSpec encoder_spec(std::int32_t height, std::int32_t width);

}  // namespace uno::nn::networks
