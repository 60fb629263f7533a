#include "nn/networks/encoder.hpp"

namespace uno::nn::networks {

NetworkSpec encoder_spec(std::int32_t height, std::int32_t width) {
  NetworkSpecBuilder b("encoder");
  const auto image = b.input("image", Shape{height, width, 1});
  const auto state = b.gru_state_input("state", kGruUnits);
  // Three stride-2 convolutions to 1/8, then a depthwise-separable block:
  // most of the receptive field for a fraction of a full 3x3's MACs.
  const auto c1 = b.conv2d("conv1", image, 8, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto c2 = b.conv2d("conv2", c1, 16, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto c3 = b.conv2d("conv3", c2, kFeatureChannels, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto d4 = b.depthwise_conv2d("dw4", c3, ConvGeometry{3, 1, 1}, Activation::kRelu);
  // No activation: signed features make the correlation's dot products informative.
  const auto features = b.conv2d("features", d4, kFeatureChannels, ConvGeometry{1, 1, 0}, Activation::kNone);
  const auto descriptor = b.grid_pool("descriptor", features, kDescriptorRows, kDescriptorCols);
  const auto embedding = b.linear("embedding", descriptor, kDescriptorEmbedding, Activation::kRelu);
  const auto next_state = b.gru("gru", embedding, state);
  b.output(features);
  b.output(descriptor);
  b.output(next_state);
  (void)image;
  return b.spec();
}

}  // namespace uno::nn::networks
