// The runtime classes on networks whose weights the tests construct with a
// known answer (every weight 0, the biases chosen): an expert that outputs
// a chosen pose, a gate forced to expert k, a graph scorer forced to keep or
// drop, an encoder whose GRU converges to a known state. Also the integer
// downsampling, the Gumbel vote, and that running allocates nothing.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "constant_network.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/expert_runner.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/gate_runner.hpp"
#include "nn/networks/graph_runner.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"
#include "support/allocation_counter.hpp"

namespace uno::nn {
namespace {

constexpr QuantParams kQ{0.05f, 0};
constexpr std::int32_t kFrameW = 640;
constexpr std::int32_t kFrameH = 480;

std::vector<std::uint8_t> gradient_frame() {
  std::vector<std::uint8_t> px(static_cast<std::size_t>(kFrameW * kFrameH));
  for (std::int32_t y = 0; y < kFrameH; ++y) {
    for (std::int32_t x = 0; x < kFrameW; ++x) px[static_cast<std::size_t>(y * kFrameW + x)] = (x + 2 * y) % 256;
  }
  return px;
}

// The encoder: zero weights; the GRU's n-gate bias makes n = tanh(1), and
// r = z = sigmoid(0) = 1/2, so H_t = (1 - 2^-t) tanh(1).
struct Encoder {
  Encoder() : net(networks::encoder_spec(96, 128), kQ) {
    net.set_input_quant(networks::kEncoderImageInput, kImageInputQuant);
    for (std::int32_t u = 0; u < networks::kGruUnits; ++u) net.set_bias("gru", 2 * networks::kGruUnits + u, 20);
  }
  test::ConstantNetwork net;
};

// Pair, experts 1..3 (expert k's raw outputs: rotation (0.1 k, -0.2, 0.05),
// t (0.3, 0, 0.4), log s 0.5), a gate and a graph scorer.
struct PairNets {
  PairNets()
      : pair(networks::pair_correlation_spec(12, 16), kQ),
        gate(networks::gate_spec(3, 12, 16), kQ),
        graph(networks::graph_scorer_spec(), kQ) {
    for (std::int32_t k = 1; k <= 3; ++k) {
      auto& e = experts.emplace_back(
          std::make_unique<test::ConstantNetwork>(networks::pose_expert_spec(k, 12, 16), kQ));
      e->set_output_quant("pose", QuantParams{0.01f, 0});
      const std::int32_t bias[] = {2 * k, -4, 1, 6, 0, 8, 10};  // x 0.05 (the input scale)
      for (std::int32_t i = 0; i < 7; ++i) e->set_bias("pose", i, bias[i]);
    }
  }
  test::ConstantNetwork pair;
  std::vector<std::unique_ptr<test::ConstantNetwork>> experts;
  test::ConstantNetwork gate;
  test::ConstantNetwork graph;
};

TEST(FrameEncoder, AreaDownsamplingIsTheRoundedBlockMean) {
  const auto px = gradient_frame();
  const ImageView frame{px.data(), kFrameW, kFrameH, kFrameW};
  const auto g = networks::choose_input_geometry(kFrameW, kFrameH, networks::kEncoderTargetPixels, 8);
  std::vector<std::int8_t> out(static_cast<std::size_t>(g.width * g.height));
  area_downsample(frame, g, out);
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{7, 3}, std::pair{127, 95}}) {
    std::int32_t sum = 0;
    for (std::int32_t dy = 0; dy < 5; ++dy) {
      for (std::int32_t dx = 0; dx < 5; ++dx) sum += frame.at(5 * x + dx, 5 * y + dy);
    }
    EXPECT_EQ(out[static_cast<std::size_t>(y * g.width + x)], (sum + 12) / 25 - 128);
  }
}

TEST(FrameEncoder, GruStateCarriesAcrossFramesAndResets) {
  Encoder enc;
  FrameEncoder fe;
  ASSERT_TRUE(fe.configure(enc.net.values(), kFrameW, kFrameH).ok());
  const auto px = gradient_frame();
  const ImageView frame{px.data(), kFrameW, kFrameH, kFrameW};
  for (int t = 1; t <= 4; ++t) {
    ASSERT_TRUE(fe.encode(frame).ok());
    const double want = (1.0 - std::pow(0.5, t)) * std::tanh(1.0) * 128.0;
    for (const std::int8_t h : fe.state()) EXPECT_NEAR(h, want, 1.0) << t;
  }
  fe.reset();
  for (const std::int8_t h : fe.state()) EXPECT_EQ(h, 0);
  ASSERT_TRUE(fe.encode(frame).ok());
  EXPECT_NEAR(fe.state()[0], 0.5 * std::tanh(1.0) * 128.0, 1.0);
  EXPECT_EQ(fe.features().size(), std::size_t{12 * 16 * 32});
  EXPECT_FALSE(fe.encode(ImageView{px.data(), 320, 240, 320}).ok());
}

TEST(FrameEncoder, RejectsAnEncoderWithAnotherImageQuantisation) {
  test::ConstantNetwork net(networks::encoder_spec(96, 128), kQ);
  FrameEncoder fe;
  EXPECT_EQ(fe.configure(net.values(), kFrameW, kFrameH).kind, ErrorKind::kBadQuant);
}

TEST(LearnedExperts, EachExpertGivesItsConstructedPose) {
  PairNets nets;
  std::vector<const NetworkValues*> experts;
  for (const auto& e : nets.experts) experts.push_back(&e->values());
  LearnedExpertRunner runner;
  const TensorDesc features{Shape{12, 16, 32}, kQ};
  ASSERT_TRUE(runner.configure(nets.pair.values(), experts, features).ok());
  std::vector<std::int8_t> fi(12 * 16 * 32, 5);
  std::vector<std::int8_t> fj(12 * 16 * 32, -3);
  ASSERT_TRUE(runner.correlate(fi, fj).ok());
  for (std::int32_t k = 1; k <= 3; ++k) {
    LearnedPose p;
    ASSERT_TRUE(runner.run(k, p).ok());
    // The output convention (pose_expert.hpp): rotation in 0.01 rad, log s from log 0.01.
    EXPECT_NEAR(p.rotation_rad[0], 0.001 * k, 1e-8);
    EXPECT_NEAR(p.rotation_rad[1], -0.002, 1e-8);
    EXPECT_NEAR(p.rotation_rad[2], 0.0005, 1e-8);
    EXPECT_NEAR(p.translation_unit[0], 0.6, 1e-6);
    EXPECT_NEAR(p.translation_unit[1], 0.0, 1e-12);
    EXPECT_NEAR(p.translation_unit[2], 0.8, 1e-6);
    EXPECT_NEAR(p.log_scale, 0.5 - 4.6, 1e-6);
  }
  LearnedPose p;
  EXPECT_FALSE(runner.run(4, p).ok());
  EXPECT_FALSE(runner.correlate(std::span(fi).first(10), fj).ok());
}

TEST(Gate, ABiasForcesEachExpertAndTiesGoToTheGeometricOne) {
  const std::vector<std::int8_t> volume(12 * 16 * 49, 1);
  const std::vector<std::int8_t> state(32, 0);
  const GeometricConfidence geo{120, 0.8, 4.0, true};
  const TensorDesc vol{Shape{12, 16, 49}, kQ};
  for (std::int32_t k = -1; k <= 3; ++k) {
    PairNets nets;
    if (k >= 0) nets.gate.set_bias("logits", k, 40);
    GateRunner gate;
    ASSERT_TRUE(gate.configure(nets.gate.values(), 3, vol).ok());
    EXPECT_EQ(gate.choose(volume, state, geo), k < 0 ? 0 : k);
    EXPECT_EQ(gate.logits().size(), 4u);
  }
  EXPECT_EQ(hard_argmax(std::vector<std::int8_t>{-3, 7, 7, 2}), 1);
}

TEST(GraphScorer, ABiasForcesKeepOrDrop) {
  const std::vector<std::int8_t> d(3 * 4 * 32, 9);
  const std::vector<std::int8_t> state(32, 0);
  const TensorDesc desc{Shape{3, 4, 32}, kQ};
  for (const std::int32_t bias : {-60, 60}) {
    PairNets nets;
    nets.graph.set_bias("keep", 0, bias);
    GraphScorer scorer;
    ASSERT_TRUE(scorer.configure(nets.graph.values(), desc).ok());
    const float logit = scorer.keep_logit(d, d, state);
    EXPECT_NEAR(logit, bias * 0.05f, 1e-5f);
    EXPECT_EQ(scorer.kept(), bias > 0);
  }
}

TEST(GraphScorer, GumbelVoteIsTheNoiseFreeLimitAtOneSampleAndSeeded) {
  Prng a(42);
  EXPECT_TRUE(keep_by_gumbel_vote(0.1f, 1, a));
  EXPECT_FALSE(keep_by_gumbel_vote(-0.1f, 1, a));
  EXPECT_EQ(a.next_u64(), Prng(42).next_u64());  // one sample draws nothing
  // Logistic noise: P(keep) = sigmoid(l); many samples vote for the sign.
  Prng b(7);
  EXPECT_TRUE(keep_by_gumbel_vote(1.0f, 101, b));
  EXPECT_FALSE(keep_by_gumbel_vote(-1.0f, 101, b));
  // The same seed, the same decisions.
  Prng c(9);
  Prng d(9);
  for (int i = 0; i < 50; ++i) {
    const float l = 0.2f * static_cast<float>(i - 25) / 25.0f;
    EXPECT_EQ(keep_by_gumbel_vote(l, 5, c), keep_by_gumbel_vote(l, 5, d));
  }
  // The share of single noisy keeps at l = 0 is about a half.
  Prng e(3);
  int keeps = 0;
  for (int i = 0; i < 2000; ++i) keeps += keep_by_gumbel_vote(0.0f, 3, e) ? 1 : 0;
  EXPECT_NEAR(keeps / 2000.0, 0.5, 0.05);
}

TEST(NetworkRunners, RunningAllocatesNothing) {
  Encoder enc;
  PairNets nets;
  FrameEncoder fe;
  ASSERT_TRUE(fe.configure(enc.net.values(), kFrameW, kFrameH).ok());
  std::vector<const NetworkValues*> experts;
  for (const auto& e : nets.experts) experts.push_back(&e->values());
  LearnedExpertRunner runner;
  ASSERT_TRUE(runner.configure(nets.pair.values(), experts, fe.features_desc()).ok());
  GateRunner gate;
  ASSERT_TRUE(gate.configure(nets.gate.values(), 3, runner.volume_desc()).ok());
  GraphScorer scorer;
  ASSERT_TRUE(scorer.configure(nets.graph.values(), fe.descriptor_desc()).ok());
  const auto px = gradient_frame();
  const ImageView frame{px.data(), kFrameW, kFrameH, kFrameW};
  std::vector<std::int8_t> keyframe(fe.features().size());
  std::vector<std::int8_t> key_descriptor(fe.descriptor().size());
  ASSERT_TRUE(fe.encode(frame).ok());
  std::ranges::copy(fe.features(), keyframe.begin());
  std::ranges::copy(fe.descriptor(), key_descriptor.begin());
  Prng prng(1);
  const std::size_t before = uno::test::allocation_count();
  for (int i = 0; i < 3; ++i) {
    ASSERT_TRUE(fe.encode(frame).ok());
    (void)scorer.keep_logit(key_descriptor, fe.descriptor(), fe.state());
    (void)keep_by_gumbel_vote(0.3f, 5, prng);
    ASSERT_TRUE(runner.correlate(keyframe, fe.features()).ok());
    const std::int32_t k = gate.choose(runner.volume(), fe.state(), GeometricConfidence{});
    LearnedPose p;
    ASSERT_TRUE(runner.run(k == 0 ? 1 : k, p).ok());
  }
  EXPECT_EQ(uno::test::allocation_count(), before);
}

}  // namespace
}  // namespace uno::nn
