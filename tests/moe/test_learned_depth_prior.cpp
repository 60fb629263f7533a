// LearnedDepthPrior: the model's depth network behind the DepthPrior seam.
// A constant network (every weight 0, the output layer's bias chosen)
// gives a known output code, so the depth the prior reports is known.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "nn/constant_network.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/model_bundle.hpp"
#include "support/allocation_counter.hpp"
#include "support/constructed_model.hpp"
#include "uno/image.hpp"
#include "uno/learned_depth_prior.hpp"

namespace uno {
namespace {

constexpr nn::QuantParams kQuant{0.05f, 0};
constexpr std::int32_t kOutputBias = 20;  // x 0.05: the network's output is 1.0 everywhere

std::unique_ptr<Model> depth_model() {
  nn::test::ConstantNetwork depth(nn::networks::depth_prior_spec(96, 128), kQuant);
  depth.set_input_quant(0, nn::kImageInputQuant);
  depth.set_bias("inverse_depth", 0, kOutputBias);
  const nn::BundleNetwork network{&depth.spec(), &depth.values()};
  std::vector<std::uint8_t> bytes;
  EXPECT_TRUE(nn::write_model_bundle(0, {&network, 1}, bytes).ok());
  auto model = Model::from_bytes(bytes, "constant depth");
  EXPECT_TRUE(static_cast<bool>(model));
  return model ? std::move(*model) : nullptr;
}

double expected_depth(double out) {
  using namespace nn::networks;
  return 1.0 / (kDepthPriorMinDisparity + (kDepthPriorMaxDisparity - kDepthPriorMinDisparity) / (1.0 + std::exp(-out)));
}

TEST(LearnedDepthPrior, AnswersTheNetworksDepthOnTheMapAndNothingOutside) {
  auto model = depth_model();
  ASSERT_NE(model, nullptr);
  auto prior = LearnedDepthPrior::create(*model, 640, 480);
  ASSERT_TRUE(prior.ok()) << prior.error().message;
  EXPECT_FALSE((*prior)->depth_at(320, 240).has_value()) << "nothing loaded yet";
  Image image(640, 480);
  Frame frame{0, 0, image.view()};
  ASSERT_TRUE((*prior)->load(frame));
  for (const auto& [u, v] : {std::pair{0.0f, 0.0f}, {320.0f, 240.0f}, {639.0f, 479.0f}, {100.5f, 7.25f}}) {
    const auto d = (*prior)->depth_at(u, v);
    ASSERT_TRUE(d.has_value()) << u << ", " << v;
    EXPECT_NEAR(*d, expected_depth(kOutputBias * kQuant.scale), 1e-6);
  }
  EXPECT_FALSE((*prior)->depth_at(-5.0f, 100.0f).has_value());
  EXPECT_FALSE((*prior)->depth_at(100.0f, 490.0f).has_value());
  EXPECT_NE((*prior)->describe().find("160x120"), std::string::npos) << (*prior)->describe();
}

TEST(LearnedDepthPrior, LoadAllocatesNothingAfterCreate) {
  auto model = depth_model();
  ASSERT_NE(model, nullptr);
  auto prior = LearnedDepthPrior::create(*model, 1241, 376);
  ASSERT_TRUE(prior.ok()) << prior.error().message;
  Image image(1241, 376);
  Frame frame{0, 0, image.view()};
  const std::size_t before = test::allocation_count();
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE((*prior)->load(frame));
    EXPECT_TRUE((*prior)->depth_at(600.0f, 200.0f).has_value());
  }
  EXPECT_EQ(test::allocation_count(), before);
}

TEST(LearnedDepthPrior, RefusesAModelWithoutADepthNetwork) {
  const auto bytes = nn::test::ConstructedModel({.learned_experts = 2, .forced_expert = 1}).bytes();
  auto model = Model::from_bytes(bytes, "no depth");
  ASSERT_TRUE(static_cast<bool>(model));
  auto prior = LearnedDepthPrior::create(**model, 640, 480);
  ASSERT_FALSE(prior.ok());
  EXPECT_NE(prior.error().message.find("no depth network"), std::string::npos) << prior.error().message;
}

TEST(LearnedDepthPrior, RefusesAFrameOfAnotherSize) {
  auto model = depth_model();
  ASSERT_NE(model, nullptr);
  auto prior = LearnedDepthPrior::create(*model, 640, 480);
  ASSERT_TRUE(prior.ok());
  Image image(320, 240);
  EXPECT_FALSE((*prior)->load(Frame{0, 0, image.view()}));
}

}  // namespace
}  // namespace uno
