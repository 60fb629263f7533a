#include "nn/networks/gate.hpp"

#include "nn/networks/encoder.hpp"
#include "nn/networks/pair_correlation.hpp"

namespace uno::nn::networks {

NetworkSpec gate_spec(std::int32_t learned_experts, std::int32_t feature_h, std::int32_t feature_w) {
  NetworkSpecBuilder b("gate");
  const auto volume = b.input("volume", Shape{feature_h, feature_w, kCorrelationChannels});
  const auto state = b.gru_state_input("state", kGruUnits);
  const auto geometric = b.input("geometric", Shape{1, 1, kGeometricFeatures});
  const auto c1 = b.conv2d("conv1", volume, 16, ConvGeometry{1, 1, 0}, Activation::kRelu);
  const auto grid = b.grid_pool("grid", c1, 3, 4);
  const auto fv = b.linear("fc_volume", grid, 32, Activation::kRelu);
  const auto fg = b.linear("fc_geometric", geometric, 16, Activation::kRelu);
  const std::int32_t parts[] = {fv, state, fg};
  const auto joined = b.concatenation("joined", parts);
  const auto fc1 = b.linear("fc1", joined, 32, Activation::kRelu);
  b.output(b.linear("logits", fc1, learned_experts + 1, Activation::kNone));
  return b.spec();
}

}  // namespace uno::nn::networks
