// The trainer's float forward pass of every UNO network definition against
// the engine's float reference (nn::FloatRunner) on the same weights and
// inputs: every tensor of the network to float tolerance. This is what
// keeps training and the runtime from drifting apart.
#include <cmath>
#include <deque>
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "core/prng.hpp"
#include "nn/float_runner.hpp"
#include "nn/networks/build_graph.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"
#include "train/spec_module.hpp"

namespace uno::train {
namespace {

constexpr float kActivationScale = 0.02f;

// Random int8 weights, per-row scales and biases, owned here (the graph borrows them).
class Weights {
 public:
  explicit Weights(std::uint64_t seed) : prng_(seed) {}

  nn::Weights make(std::int64_t rows, std::int64_t per_row, float input_scale) {
    auto& w = bytes_.emplace_back(static_cast<std::size_t>(rows * per_row));
    for (auto& v : w) v = static_cast<std::int8_t>(static_cast<std::int32_t>(prng_.uniform(255)) - 127);
    auto& s = scales_.emplace_back(static_cast<std::size_t>(rows));
    // ~unit gain: uniform int8 weights have sigma ~73.
    for (auto& v : s) v = static_cast<float>((0.5 + prng_.uniform01()) / (73.0 * std::sqrt(double(per_row))));
    auto& b = biases_.emplace_back(static_cast<std::size_t>(rows));
    for (std::size_t r = 0; r < b.size(); ++r) {
      // A real bias in [-0.2, 0.2].
      b[r] = static_cast<std::int32_t>(std::lround((prng_.uniform01() - 0.5) * 0.4 / (input_scale * s[r])));
    }
    return {w.data(), s.data(), b.data()};
  }
  Prng& prng() { return prng_; }

 private:
  Prng prng_;
  std::deque<std::vector<std::int8_t>> bytes_;
  std::deque<std::vector<float>> scales_;
  std::deque<std::vector<std::int32_t>> biases_;
};

nn::NetworkValues random_values(const nn::NetworkSpec& spec, Weights& w) {
  nn::NetworkValues v;
  for (auto& q : v.inputs) q = {kActivationScale, 0};
  for (std::int32_t i = 0; i < spec.layer_count; ++i) {
    const nn::SpecLayer& l = spec.layers[static_cast<std::size_t>(i)];
    const nn::Shape in = spec.tensor_shape(l.inputs[0]);
    const float in_scale = l.inputs[0] < spec.input_count &&
                                   spec.inputs[static_cast<std::size_t>(l.inputs[0])].gru_state
                               ? nn::kGruStateScale
                               : kActivationScale;
    auto& lv = v.layers[static_cast<std::size_t>(i)];
    lv.output = {kActivationScale, 0};
    const std::int64_t k = l.kernel;
    switch (l.kind) {
      case nn::LayerKind::kConv2d: lv.weights = w.make(l.output.c, k * k * in.c, in_scale); break;
      case nn::LayerKind::kDepthwiseConv2d: lv.weights = w.make(in.c, k * k, in_scale); break;
      case nn::LayerKind::kLinear: lv.weights = w.make(l.output.c, in.elements(), in_scale); break;
      case nn::LayerKind::kGru:
        lv.weights = w.make(3 * l.output.c, in.elements(), in_scale);
        lv.recurrent = w.make(3 * l.output.c, l.output.c, nn::kGruStateScale);
        break;
      default: break;
    }
    if (!l.bias) lv.weights.bias = lv.recurrent.bias = nullptr;
  }
  return v;
}

// Runs both on random inputs; returns the worst |torch - reference| / (1 + max |reference|) over all tensors.
double worst_relative_error(const nn::NetworkSpec& spec, std::uint64_t seed) {
  Weights w(seed);
  const nn::NetworkValues values = random_values(spec, w);
  nn::Graph graph;
  EXPECT_TRUE(nn::build_graph(spec, values, graph).ok()) << spec.name;
  nn::FloatRunner reference;
  EXPECT_TRUE(reference.configure(graph).ok());
  SpecModule module(spec);
  module->load_dequantised(graph);
  std::vector<torch::Tensor> inputs;
  for (std::int32_t i = 0; i < spec.input_count; ++i) {
    const nn::SpecInput& in = spec.inputs[static_cast<std::size_t>(i)];
    auto hwc = torch::rand({1, in.shape.h, in.shape.w, in.shape.c}) * (in.gru_state ? 1.8 : 1.0) -
               (in.gru_state ? 0.9 : 0.0);
    std::copy_n(hwc.data_ptr<float>(), hwc.numel(), reference.tensor(i).begin());
    inputs.push_back(hwc.permute({0, 3, 1, 2}).contiguous());
  }
  reference.invoke();
  const auto got = module->forward_all(inputs);
  double worst = 0.0;
  for (std::int32_t t = spec.input_count; t < spec.tensor_count(); ++t) {
    const auto ours = got[static_cast<std::size_t>(t)].permute({0, 2, 3, 1}).contiguous();
    const auto theirs = reference.tensor(t);
    EXPECT_EQ(static_cast<std::size_t>(ours.numel()), theirs.size()) << spec.name << " tensor " << t;
    double scale = 0.0;
    for (const float v : theirs) scale = std::max(scale, double(std::abs(v)));
    for (std::size_t i = 0; i < theirs.size(); ++i) {
      const double e = std::abs(double(ours.data_ptr<float>()[i]) - theirs[i]) / (1.0 + scale);
      worst = std::max(worst, e);
    }
    // Not vacuous: the network produces something.
    EXPECT_GT(scale, 0.0) << spec.name << " tensor " << t << " is all zero";
  }
  return worst;
}

constexpr double kTolerance = 2e-5;

TEST(SpecModule, EncoderMatchesTheEngineFloatReference) {
  EXPECT_LT(worst_relative_error(nn::networks::encoder_spec(32, 40), 1), kTolerance);
}

TEST(SpecModule, PairCorrelationMatchesTheEngineFloatReference) {
  EXPECT_LT(worst_relative_error(nn::networks::pair_correlation_spec(6, 7), 2), kTolerance);
}

TEST(SpecModule, PoseExpertMatchesTheEngineFloatReference) {
  EXPECT_LT(worst_relative_error(nn::networks::pose_expert_spec(1, 12, 16), 3), kTolerance);
}

TEST(SpecModule, GateAndGraphScorerMatchTheEngineFloatReference) {
  EXPECT_LT(worst_relative_error(nn::networks::gate_spec(5, 12, 16), 4), kTolerance);
  EXPECT_LT(worst_relative_error(nn::networks::graph_scorer_spec(), 5), kTolerance);
}

TEST(SpecModule, DepthPriorMatchesTheEngineFloatReference) {
  EXPECT_LT(worst_relative_error(nn::networks::depth_prior_spec(24, 32), 6), kTolerance);
}

// Layer kinds no shipped network uses yet, with the padding cases the
// engine accepts beyond torch's own pools.
TEST(SpecModule, PoolsAndGlobalAverageMatchTheEngineFloatReference) {
  nn::NetworkSpecBuilder b("pools");
  const auto x = b.input("x", nn::Shape{9, 11, 3});
  const auto c = b.conv2d("conv", x, 4, nn::ConvGeometry{3, 1, 1}, nn::Activation::kRelu6);
  const auto m = b.max_pool("max", c, nn::PoolGeometry{3, 2, 2});
  const auto a = b.average_pool("avg", c, nn::PoolGeometry{3, 2, 2});
  const std::int32_t both[] = {m, a};
  const auto g = b.global_average_pool("global", b.concatenation("cat", both));
  b.output(b.linear("fc", g, 5, nn::Activation::kNone));
  EXPECT_LT(worst_relative_error(b.spec(), 7), kTolerance);
}

}  // namespace
}  // namespace uno::train
