// Every int8 layer against its float reference on random inputs, weights
// and quantisation. Tolerance: the int8 output is the float result rounded
// to the output grid (0.5 LSB), plus gemmlowp's two-step rounding, which
// adds up to 0.5 / 2^right_shift (right shifts are >= 6 for these layers'
// scales: 0.51 LSB); pooling and concatenation round once (0.5 LSB plus
// 1e-3 for the float reference's own rounding); the GRU, whose gates go
// through Q.12 / Q0.15 and the lookup tables, within 0.6 LSB of its 1/128 grid.
#include <cstdio>

#include <gtest/gtest.h>

#include "random_model.hpp"

namespace uno::nn {
namespace {

using test::ErrorStats;
using test::RandomWeights;

constexpr double kRequantToleranceLsb = 0.51;
constexpr double kSingleRoundingToleranceLsb = 0.5 + 1e-3;
constexpr double kGruToleranceLsb = 0.6;
constexpr int kTrials = 12;

void report(const char* layer, const ErrorStats& s) {
  std::printf("[ int8 vs float ] %-22s max %.4f LSB, mean %.4f LSB over %zu values\n", layer, s.max_lsb, s.mean_lsb,
              s.values);
}

ErrorStats merge(ErrorStats a, const ErrorStats& b) {
  const std::size_t n = a.values + b.values;
  a.mean_lsb = n == 0 ? 0.0 : (a.mean_lsb * a.values + b.mean_lsb * b.values) / n;
  a.max_lsb = a.max_lsb > b.max_lsb ? a.max_lsb : b.max_lsb;
  a.values = n;
  return a;
}

// The errors of kTrials trials, merged; trial(t) builds trial t's graph and compares it.
template <typename Trial>
ErrorStats over_trials(Trial&& trial) {
  ErrorStats all;
  for (int t = 0; t < kTrials; ++t) all = merge(all, trial(t));
  return all;
}

// Prints a layer's errors and checks the worst against tolerance_lsb.
void expect_within(const char* layer, const ErrorStats& s, double tolerance_lsb) {
  report(layer, s);
  EXPECT_LE(s.max_lsb, tolerance_lsb);
}

QuantParams random_quant(Prng& prng, float scale) {
  return {scale * static_cast<float>(0.5 + prng.uniform01()), static_cast<std::int32_t>(prng.uniform(101)) - 50};
}

// conv kernel k, stride s, pad p, activation a, over random channel counts.
ErrorStats conv_trials(std::int32_t k, std::int32_t s, std::int32_t p, Activation a, bool depthwise) {
  return over_trials([&](int trial) {
    RandomWeights rw(1000 + static_cast<std::uint64_t>(trial) * 7 + static_cast<std::uint64_t>(k));
    const std::int32_t cin = 1 + static_cast<std::int32_t>(rw.prng().uniform(24));
    const std::int32_t cout = depthwise ? cin : 1 + static_cast<std::int32_t>(rw.prng().uniform(24));
    const QuantParams in_q = random_quant(rw.prng(), 0.02f);
    const std::size_t taps = static_cast<std::size_t>(k * k) * static_cast<std::size_t>(depthwise ? 1 : cin);
    QuantParams out_q = random_quant(rw.prng(), test::output_scale_for(taps, in_q.scale, 0.01f));
    const std::int32_t bias = static_cast<std::int32_t>(taps) * 2000;
    Graph g;
    const std::int32_t x = g.add_input(Shape{9, 11, cin}, in_q);
    const ConvGeometry geo{k, s, p};
    const std::int32_t y =
        depthwise ? g.add_depthwise_conv2d(x, geo, a, rw.make(static_cast<std::size_t>(cin), taps, 0.01f, bias), out_q)
                  : g.add_conv2d(x, cout, geo, a, rw.make(static_cast<std::size_t>(cout), taps, 0.01f, bias), out_q);
    g.mark_output(y);
    EXPECT_TRUE(g.status().ok()) << g.status().what;
    return test::int8_vs_float(g, rw.prng());
  });
}

TEST(Int8VsFloat, Conv3x3Stride1Pad1) {
  expect_within("conv 3x3 s1 p1", conv_trials(3, 1, 1, Activation::kNone, false), kRequantToleranceLsb);
}

TEST(Int8VsFloat, Conv3x3Stride2Relu) {
  expect_within("conv 3x3 s2 p1 relu", conv_trials(3, 2, 1, Activation::kRelu, false), kRequantToleranceLsb);
}

TEST(Int8VsFloat, Conv1x1Relu6) {
  expect_within("conv 1x1 relu6", conv_trials(1, 1, 0, Activation::kRelu6, false), kRequantToleranceLsb);
}

TEST(Int8VsFloat, Depthwise3x3) {
  const ErrorStats s1 = conv_trials(3, 1, 1, Activation::kRelu, true);
  const ErrorStats s2 = conv_trials(3, 2, 1, Activation::kNone, true);
  expect_within("depthwise 3x3 s1/s2", merge(s1, s2), kRequantToleranceLsb);
}

TEST(Int8VsFloat, Linear) {
  const ErrorStats all = over_trials([](int trial) {
    RandomWeights rw(2000 + static_cast<std::uint64_t>(trial));
    const std::int32_t n = 1 + static_cast<std::int32_t>(rw.prng().uniform(300));
    const std::int32_t units = 1 + static_cast<std::int32_t>(rw.prng().uniform(40));
    const QuantParams in_q = random_quant(rw.prng(), 0.05f);
    const QuantParams out_q = random_quant(rw.prng(),
                                           test::output_scale_for(static_cast<std::size_t>(n), in_q.scale, 0.01f));
    Graph g;
    const std::int32_t x = g.add_input(Shape{1, 1, n}, in_q);
    g.mark_output(g.add_linear(x, units, trial % 2 == 0 ? Activation::kNone : Activation::kRelu,
                               rw.make(static_cast<std::size_t>(units), static_cast<std::size_t>(n), 0.01f, 5000),
                               out_q));
    return test::int8_vs_float(g, rw.prng());
  });
  expect_within("linear", all, kRequantToleranceLsb);
}

TEST(Int8VsFloat, Pooling) {
  ErrorStats max_all;
  ErrorStats avg_all;
  for (int trial = 0; trial < kTrials; ++trial) {
    Prng prng(3000 + static_cast<std::uint64_t>(trial));
    const QuantParams q = random_quant(prng, 0.1f);
    const PoolGeometry geo{2 + trial % 2, 2, trial % 2};
    for (int kind = 0; kind < 3; ++kind) {
      Graph g;
      const std::int32_t x = g.add_input(Shape{7, 10, 5}, q);
      g.mark_output(kind == 0 ? g.add_max_pool(x, geo)
                              : (kind == 1 ? g.add_average_pool(x, geo)
                                           : g.add_global_average_pool(x, random_quant(prng, 0.02f))));
      const ErrorStats s = test::int8_vs_float(g, prng);
      if (kind == 0) max_all = merge(max_all, s);
      if (kind != 0) avg_all = merge(avg_all, s);
    }
  }
  expect_within("max pool", max_all, 1e-4);  // the same grid value; float dequantisation only
  expect_within("average pool (+global)", avg_all, kSingleRoundingToleranceLsb);
}

TEST(Int8VsFloat, ConcatenationWithRequantisation) {
  const ErrorStats all = over_trials([](int trial) {
    Prng prng(4000 + static_cast<std::uint64_t>(trial));
    const QuantParams qa = random_quant(prng, 0.05f);
    const QuantParams qb = trial % 3 == 0 ? qa : random_quant(prng, 0.05f);
    const QuantParams qo = trial % 3 == 0 ? qa : random_quant(prng, 0.08f);
    Graph g;
    const std::int32_t a = g.add_input(Shape{4, 5, 3}, qa);
    const std::int32_t b = g.add_input(Shape{4, 5, 6}, qb);
    const std::int32_t ins[] = {a, b};
    g.mark_output(g.add_concatenation(ins, qo));
    return test::int8_vs_float(g, prng);
  });
  expect_within("concatenation", all, kSingleRoundingToleranceLsb);
}

TEST(Int8VsFloat, Correlation) {
  const ErrorStats all = over_trials([](int trial) {
    Prng prng(5000 + static_cast<std::uint64_t>(trial));
    const std::int32_t c = 1 + static_cast<std::int32_t>(prng.uniform(32));
    const QuantParams qa = random_quant(prng, 0.05f);
    const QuantParams qb = random_quant(prng, 0.05f);
    // The mean of c products of two full-range values: about 128^2 / 3 / sqrt(c) in sigma.
    const float sigma = qa.scale * qb.scale * 5461.0f / std::sqrt(static_cast<float>(c));
    const QuantParams qo = random_quant(prng, 3.0f * sigma / 127.0f);
    Graph g;
    const std::int32_t a = g.add_input(Shape{6, 8, c}, qa);
    const std::int32_t b = g.add_input(Shape{6, 8, c}, qb);
    g.mark_output(g.add_correlation(a, b, 1 + trial % 3, qo));
    return test::int8_vs_float(g, prng);
  });
  expect_within("correlation", all, kRequantToleranceLsb);
}

TEST(Int8VsFloat, GruCell) {
  const ErrorStats all = over_trials([](int trial) {
    RandomWeights rw(6000 + static_cast<std::uint64_t>(trial));
    const std::int32_t nx = 1 + static_cast<std::int32_t>(rw.prng().uniform(64));
    const std::int32_t units = 1 + static_cast<std::int32_t>(rw.prng().uniform(48));
    const QuantParams xq = random_quant(rw.prng(), 0.02f);
    // Weight scales that put the pre-activations at a few units (sigmoid and tanh's working range).
    const float wx = 3.0f / (std::sqrt(static_cast<float>(nx)) * 74.0f * 128.0f * xq.scale);
    const float wh = 3.0f / (std::sqrt(static_cast<float>(units)) * 74.0f * 0.58f);
    const auto rows = static_cast<std::size_t>(3 * units);
    const GruWeights w{rw.make(rows, static_cast<std::size_t>(nx), wx, 3000),
                       rw.make(rows, static_cast<std::size_t>(units), wh, 3000)};
    Graph g;
    const std::int32_t x = g.add_input(Shape{1, 1, nx}, xq);
    const std::int32_t h = g.add_input(Shape{1, 1, units}, kGruStateQuant);
    g.mark_output(g.add_gru(x, h, units, w));
    EXPECT_TRUE(g.status().ok()) << g.status().what;
    return test::int8_vs_float(g, rw.prng());
  });
  expect_within("GRU cell", all, kGruToleranceLsb);
}

}  // namespace
}  // namespace uno::nn
