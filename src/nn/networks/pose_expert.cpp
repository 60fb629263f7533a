#include "nn/networks/pose_expert.hpp"

#include <array>

#include "nn/networks/pair_correlation.hpp"

namespace uno::nn::networks {

const char* expert_name(std::int32_t k) {
  static constexpr std::array<const char*, kMaxLearnedExperts> kNames = {"expert1", "expert2", "expert3", "expert4",
                                                                         "expert5", "expert6", "expert7", "expert8"};
  return k >= 1 && k <= kMaxLearnedExperts ? kNames[static_cast<std::size_t>(k - 1)] : "";
}

NetworkSpec pose_expert_spec(std::int32_t k, std::int32_t feature_h, std::int32_t feature_w) {
  NetworkSpecBuilder b(expert_name(k));
  const auto volume = b.input("volume", Shape{feature_h, feature_w, kCorrelationChannels});
  const auto c1 = b.conv2d("conv1", volume, 32, ConvGeometry{1, 1, 0}, Activation::kRelu);
  const auto c2 = b.conv2d("conv2", c1, 32, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto grid = b.grid_pool("grid", c2, 3, 4);
  const auto fc1 = b.linear("fc1", grid, 64, Activation::kRelu);
  b.output(b.linear("pose", fc1, kPoseOutputs, Activation::kNone));
  return b.spec();
}

}  // namespace uno::nn::networks
