// PairFeatures: what the expert of a window pair reads beside the shared
// tracks (ExpertInput::features): with a model, the learned experts'
// encodings of both keyframes (moe::PairEncodings, kept by MoeFrontend when
// each became a keyframe). Without them the MoE expert answers
// geometrically, as it does on any pair it has no encodings for.
#pragma once

#include <cstdint>

namespace uno {

class PairFeatures {
 public:
  virtual ~PairFeatures() = default;
  // The features of keyframes frame_i (older) and frame_j, or nullptr when
  // either was not kept. Valid until the next call; allocates nothing.
  virtual const void* pair_features(std::uint64_t frame_i, std::uint64_t frame_j) = 0;
};

}  // namespace uno
