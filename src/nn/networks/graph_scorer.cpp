#include "nn/networks/graph_scorer.hpp"

#include "nn/networks/encoder.hpp"

namespace uno::nn::networks {

NetworkSpec graph_scorer_spec() {
  NetworkSpecBuilder b("graph");
  const Shape descriptor{kDescriptorRows, kDescriptorCols, kFeatureChannels};
  const auto di = b.input("descriptor_i", descriptor);
  const auto dj = b.input("descriptor_j", descriptor);
  const auto state = b.gru_state_input("state", kGruUnits);
  const auto corr = b.correlation("correlation", di, dj, kDescriptorDisplacement);
  const auto fc = b.linear("fc_correlation", corr, 32, Activation::kRelu);
  const std::int32_t parts[] = {fc, state};
  const auto joined = b.concatenation("joined", parts);
  const auto fc1 = b.linear("fc1", joined, 16, Activation::kRelu);
  b.output(b.linear("keep", fc1, 1, Activation::kNone));
  return b.spec();
}

}  // namespace uno::nn::networks
