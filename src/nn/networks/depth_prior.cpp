#include "nn/networks/depth_prior.hpp"

namespace uno::nn::networks {

NetworkSpec depth_prior_spec(std::int32_t height, std::int32_t width) {
  NetworkSpecBuilder b("depth");
  const auto image = b.input("image", Shape{height, width, 1});
  const auto e1 = b.conv2d("enc1", image, 8, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto e2 = b.conv2d("enc2", e1, 16, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto e3 = b.conv2d("enc3", e2, 32, ConvGeometry{3, 2, 1}, Activation::kRelu);
  const auto e4 = b.depthwise_conv2d("enc4_dw", e3, ConvGeometry{3, 1, 1}, Activation::kRelu);
  const auto e5 = b.conv2d("enc4_pw", e4, 32, ConvGeometry{1, 1, 0}, Activation::kRelu);
  // Decoder: nearest upsampling, the encoder's skip, a 1x1 mix and a
  // depthwise 3x3 (U-Net-like at a fraction of full 3x3 convolutions' MACs).
  const auto u1 = b.upsample2x("up1", e5);
  const std::int32_t skip1[] = {u1, e2};
  const auto m1 = b.conv2d("dec1_pw", b.concatenation("skip1", skip1), 16, ConvGeometry{1, 1, 0}, Activation::kRelu);
  const auto d1 = b.depthwise_conv2d("dec1_dw", m1, ConvGeometry{3, 1, 1}, Activation::kRelu);
  const auto u2 = b.upsample2x("up2", d1);
  const std::int32_t skip2[] = {u2, e1};
  const auto m2 = b.conv2d("dec2_pw", b.concatenation("skip2", skip2), 8, ConvGeometry{1, 1, 0}, Activation::kRelu);
  b.output(b.conv2d("inverse_depth", m2, 1, ConvGeometry{3, 1, 1}, Activation::kNone));
  return b.spec();
}

}  // namespace uno::nn::networks
