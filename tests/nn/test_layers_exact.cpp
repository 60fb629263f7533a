// Hand-computed cases: each layer on a few values whose answer is worked out
// in the comments, run through the interpreter (graph -> arena -> kernel).
#include <algorithm>
#include <initializer_list>
#include <vector>

#include <gtest/gtest.h>

#include "nn/graph.hpp"
#include "nn/graph_macs.hpp"
#include "nn/interpreter.hpp"

namespace uno::nn {
namespace {

constexpr QuantParams kUnit{1.0f, 0};

std::vector<std::int8_t> run(Graph& g, std::initializer_list<std::initializer_list<int>> inputs) {
  Interpreter interp;
  EXPECT_TRUE(g.status().ok()) << g.status().what;
  const Status s = interp.configure(g);
  EXPECT_TRUE(s.ok()) << s.what;
  if (!s.ok()) return {};
  std::size_t k = 0;
  for (const auto& values : inputs) {
    auto t = interp.tensor(g.inputs()[k++]);
    std::size_t i = 0;
    for (const int v : values) t[i++] = static_cast<std::int8_t>(v);
  }
  EXPECT_TRUE(interp.invoke().ok());
  const auto out = interp.tensor(g.outputs()[0]);
  return {out.begin(), out.end()};
}

std::vector<std::int8_t> bytes(std::initializer_list<int> v) { return {v.begin(), v.end()}; }

// 3x3 map 1..9, a 3x3 kernel of ones, padding 1: each output is the sum of
// the in-map neighbourhood, e.g. the corner 1 + 2 + 4 + 5 = 12.
TEST(LayersExact, Conv3x3SumsNeighbourhoods) {
  const std::vector<std::int8_t> w(9, 1);
  const float scale = 1.0f;
  for (const std::int32_t stride : {1, 2}) {
    Graph g;
    const auto x = g.add_input(Shape{3, 3, 1}, QuantParams{1.0f, 10});  // zero point 10: stored v + 10
    g.mark_output(
        g.add_conv2d(x, 1, ConvGeometry{3, stride, 1}, Activation::kNone, Weights{w.data(), &scale, nullptr}, kUnit));
    const auto out = run(g, {{11, 12, 13, 14, 15, 16, 17, 18, 19}});
    EXPECT_EQ(out, stride == 1 ? bytes({12, 21, 16, 27, 45, 33, 24, 39, 28}) : bytes({12, 16, 24, 28}));
  }
}

// 1x1, two channels: out0 = (4 * 1 + 5 * 2 + 10) * 0.5 = 12; out1 = (4 * 3 -
// 5 * 1 - 3) * 0.25 = 1. With ReLU6 at output scale 0.5 the clamp is
// q = 12; out0 = 24 -> 12 and a negative out1 -> 0.
TEST(LayersExact, Conv1x1PerChannelScalesAndRelu6) {
  const std::vector<std::int8_t> w = {1, 2, 3, -1};
  const float scales[] = {0.5f, 0.25f};
  const std::int32_t bias[] = {10, -3};
  Graph g;
  const auto x = g.add_input(Shape{1, 1, 2}, kUnit);
  g.mark_output(g.add_conv2d(x, 2, ConvGeometry{1, 1, 0}, Activation::kNone, Weights{w.data(), scales, bias}, kUnit));
  EXPECT_EQ(run(g, {{4, 5}}), bytes({12, 1}));

  const std::int32_t bias6[] = {10, -20};
  Graph g6;
  const auto x6 = g6.add_input(Shape{1, 1, 2}, kUnit);
  g6.mark_output(g6.add_conv2d(x6, 2, ConvGeometry{1, 1, 0}, Activation::kRelu6, Weights{w.data(), scales, bias6},
                               QuantParams{0.5f, 0}));
  EXPECT_EQ(run(g6, {{4, 5}}), bytes({12, 0}));  // 12 real -> 24 q -> clamp 12 (= 6.0); -13 * 0.25 / 0.5 -> 0
}

// Channel 0 has a centre-only kernel (identity), channel 1 all ones (the
// count of in-map taps: 4 at corners, 6 on edges, 9 in the centre).
TEST(LayersExact, DepthwiseFiltersEachChannelAlone) {
  std::vector<std::int8_t> w(18, 0);
  for (int tap = 0; tap < 9; ++tap) w[static_cast<std::size_t>(tap * 2 + 1)] = 1;
  w[4 * 2] = 1;
  const float scales[] = {1.0f, 1.0f};
  Graph g;
  const auto x = g.add_input(Shape{3, 3, 2}, kUnit);
  g.mark_output(
      g.add_depthwise_conv2d(x, ConvGeometry{3, 1, 1}, Activation::kNone, Weights{w.data(), scales, nullptr}, kUnit));
  const auto out = run(g, {{1, 1, 2, 1, 3, 1, 4, 1, 5, 1, 6, 1, 7, 1, 8, 1, 9, 1}});
  EXPECT_EQ(out, bytes({1, 4, 2, 6, 3, 4, 4, 6, 5, 9, 6, 6, 7, 4, 8, 6, 9, 4}));
}

// [1 2 3] . [1 1 1] = 6; [1 2 3] . [1 -1 0] + 100 = 99.
TEST(LayersExact, LinearIsAMatrixVectorProduct) {
  const std::vector<std::int8_t> w = {1, 1, 1, 1, -1, 0};
  const float scales[] = {1.0f, 1.0f};
  const std::int32_t bias[] = {0, 100};
  Graph g;
  const auto x = g.add_input(Shape{1, 1, 3}, kUnit);
  g.mark_output(g.add_linear(x, 2, Activation::kNone, Weights{w.data(), scales, bias}, kUnit));
  EXPECT_EQ(run(g, {{1, 2, 3}}), bytes({6, 99}));
}

// A 4x4 map 0..15 in 2x2 windows: max 5 7 13 15; mean 2.5 4.5 10.5 12.5,
// rounded half away from zero to 3 5 11 13; the negated map's means to -3 ...
TEST(LayersExact, PoolingMaxAverageAndGlobal) {
  std::initializer_list<int> ramp = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15};
  std::initializer_list<int> neg = {0, -1, -2, -3, -4, -5, -6, -7, -8, -9, -10, -11, -12, -13, -14, -15};
  Graph gm;
  gm.mark_output(gm.add_max_pool(gm.add_input(Shape{4, 4, 1}, kUnit), PoolGeometry{2, 2, 0}));
  EXPECT_EQ(run(gm, {ramp}), bytes({5, 7, 13, 15}));
  Graph ga;
  ga.mark_output(ga.add_average_pool(ga.add_input(Shape{4, 4, 1}, kUnit), PoolGeometry{2, 2, 0}));
  EXPECT_EQ(run(ga, {ramp}), bytes({3, 5, 11, 13}));
  EXPECT_EQ(run(ga, {neg}), bytes({-3, -5, -11, -13}));
  Graph gg;  // 2 x 3: (1 + ... + 6) / 6 = 3.5 -> 4; at output scale 0.25, zero point -100: 14 - 100
  gg.mark_output(gg.add_global_average_pool(gg.add_input(Shape{2, 3, 1}, kUnit), kUnit));
  EXPECT_EQ(run(gg, {{1, 2, 3, 4, 5, 6}}), bytes({4}));
  Graph gq;
  gq.mark_output(gq.add_global_average_pool(gq.add_input(Shape{2, 3, 1}, kUnit), QuantParams{0.25f, -100}));
  EXPECT_EQ(run(gq, {{1, 2, 3, 4, 5, 6}}), bytes({-86}));
}

// b at scale 0.5, zero point 4: (10 - 4) * 0.5 = 3, (20 - 4) * 0.5 = 8.
TEST(LayersExact, ConcatenationRequantisesAnInputOfOtherScale) {
  Graph g;
  const auto a = g.add_input(Shape{1, 1, 2}, kUnit);
  const auto b = g.add_input(Shape{1, 1, 2}, QuantParams{0.5f, 4});
  const std::int32_t ins[] = {a, b};
  g.mark_output(g.add_concatenation(ins, kUnit));
  EXPECT_EQ(run(g, {{1, 2}, {10, 20}}), bytes({1, 2, 3, 8}));
}

// One row of two pixels, one channel, window +-1: only dy = 0 lies in the
// map (channels 3, 4, 5 = dx -1, 0, +1); outside, the output is real zero
// (its zero point, 3). a = (2, 3), b = (5, 7): x = 0 -> 0, 10, 14; x = 1 ->
// 15, 21, 0.
TEST(LayersExact, CorrelationOverDisplacements) {
  Graph g;
  const auto a = g.add_input(Shape{1, 2, 1}, kUnit);
  const auto b = g.add_input(Shape{1, 2, 1}, kUnit);
  g.mark_output(g.add_correlation(a, b, 1, QuantParams{1.0f, 3}));
  EXPECT_EQ(run(g, {{2, 3}, {5, 7}}), bytes({3, 3, 3, 3, 13, 17, 3, 3, 3,  //
                                             3, 3, 3, 18, 24, 3, 3, 3, 3}));
}

// Zero weights, so only biases act. (a) No bias: z = 0.5, n = 0, h' = h / 2:
// 64 -> 32, -63 -> -31.5 -> -32. (b) n's bias 1.0, z's -8: n = tanh(1) =
// 24956 / 32768, z = 11 / 32768, h = 0: h' = 24956 - 8 = 24948 in Q0.15 ->
// 97.45 -> 97 in Q0.7.
TEST(LayersExact, GruCellBlendsStateAndCandidate) {
  // 3 gates x 2 units rows; the input weights have 1 column (x), the
  // recurrent ones 2 (h).
  const std::vector<std::int8_t> zeros(12, 0);
  const std::vector<float> ones(6, 1.0f);
  const std::int32_t no_bias[6] = {};
  const std::int32_t bias[6] = {0, 0, -8, -8, 1, 1};  // rows r0 r1 z0 z1 n0 n1; x scale 1 -> bias in reals
  for (const bool biased : {false, true}) {
    Graph g;
    const auto x = g.add_input(Shape{1, 1, 1}, kUnit);
    const auto h = g.add_input(Shape{1, 1, 2}, kGruStateQuant);
    const GruWeights w{Weights{zeros.data(), ones.data(), biased ? bias : no_bias},
                       Weights{zeros.data(), ones.data(), nullptr}};
    g.mark_output(g.add_gru(x, h, 2, w));
    const auto out = biased ? run(g, {{5}, {0, 0}}) : run(g, {{5}, {64, -63}});
    EXPECT_EQ(out, biased ? bytes({97, 97}) : bytes({32, -32}));
  }
}

// 3x3 conv 2 -> 4 channels on 5x5, stride 1, pad 1: 25 * 4 * 9 * 2 = 1800;
// depthwise 3x3 on its 5x5x4 output: 25 * 4 * 9 = 900; linear 100 -> 3: 300;
// GRU 3 -> 2: 3 * 2 * (3 + 2) = 30; pooling 0.
TEST(LayersExact, MacCounts) {
  const std::vector<std::int8_t> w(400, 1);
  const std::vector<float> s(8, 1.0f);
  Graph g;
  const auto x = g.add_input(Shape{5, 5, 2}, kUnit);
  const auto c = g.add_conv2d(x, 4, ConvGeometry{3, 1, 1}, Activation::kNone, Weights{w.data(), s.data(), nullptr},
                              kUnit);
  const auto d = g.add_depthwise_conv2d(c, ConvGeometry{3, 1, 1}, Activation::kNone,
                                        Weights{w.data(), s.data(), nullptr}, kUnit);
  const auto f = g.add_linear(d, 3, Activation::kNone, Weights{w.data(), s.data(), nullptr}, kUnit);
  const auto h = g.add_input(Shape{1, 1, 2}, kGruStateQuant);
  g.mark_output(
      g.add_gru(f, h, 2, GruWeights{Weights{w.data(), s.data(), nullptr}, Weights{w.data(), s.data(), nullptr}}));
  g.mark_output(g.add_max_pool(d, PoolGeometry{}));
  ASSERT_TRUE(g.status().ok()) << g.status().what;
  EXPECT_EQ(layer_macs(g.layers()[0], g), 1800);
  EXPECT_EQ(layer_macs(g.layers()[1], g), 900);
  EXPECT_EQ(layer_macs(g.layers()[2], g), 300);
  EXPECT_EQ(layer_macs(g.layers()[3], g), 30);
  EXPECT_EQ(graph_macs(g), 1800 + 900 + 300 + 30);
}

TEST(LayersExact, GraphRejectsBadLayers) {
  Graph g;
  const auto a = g.add_input(Shape{2, 2, 1}, kUnit);
  const auto b = g.add_input(Shape{3, 2, 1}, kUnit);
  const std::int32_t ins[] = {a, b};
  EXPECT_EQ(g.add_concatenation(ins, kUnit), -1);
  EXPECT_EQ(g.status().kind, ErrorKind::kBadShape);
  EXPECT_EQ(g.add_max_pool(a, PoolGeometry{}), -1);  // sticky: later calls fail too

  Graph h;
  const auto x = h.add_input(Shape{1, 1, 4}, kUnit);
  EXPECT_EQ(h.add_gru(x, x, 4, GruWeights{}), -1);
  EXPECT_EQ(h.status().kind, ErrorKind::kMissingWeights);

  Graph c;
  const auto y = c.add_input(Shape{4, 4, 1}, kUnit);
  const std::int8_t w[4] = {};
  const float s = 1.0f;
  EXPECT_EQ(c.add_conv2d(y, 1, ConvGeometry{2, 0, 0}, Activation::kNone, Weights{w, &s, nullptr}, kUnit), -1);
  EXPECT_EQ(c.status().kind, ErrorKind::kBadParams);

  Graph q;
  EXPECT_EQ(q.add_input(Shape{1, 1, 1}, QuantParams{0.0f, 0}), -1);
  EXPECT_EQ(q.status().kind, ErrorKind::kBadQuant);
  EXPECT_EQ(q.add_correlation(7, 7, 1, kUnit), -1);

  Interpreter interp;
  EXPECT_EQ(interp.invoke().kind, ErrorKind::kNotConfigured);
  EXPECT_EQ(interp.configure(q).kind, ErrorKind::kBadQuant);
}

}  // namespace
}  // namespace uno::nn
