#include "nn/networks/pair_correlation.hpp"

#include "nn/networks/encoder.hpp"

namespace uno::nn::networks {

NetworkSpec pair_correlation_spec(std::int32_t feature_h, std::int32_t feature_w) {
  NetworkSpecBuilder b("pair");
  const auto a = b.input("features_i", Shape{feature_h, feature_w, kFeatureChannels});
  const auto c = b.input("features_j", Shape{feature_h, feature_w, kFeatureChannels});
  b.output(b.correlation("volume", a, c, kCorrelationDisplacement));
  return b.spec();
}

}  // namespace uno::nn::networks
