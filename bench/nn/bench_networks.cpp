// Time, MACs and parameters of every UNO network at a 640 x 480 camera
// (encoder input 128 x 96, depth input 160 x 120), single-threaded, and
// the learned depth prior's whole keyframe (downsampling, network, table). The
// weights are all zero (tests/nn/constant_network.hpp): the integer kernels
// take the same time whatever the values, and no model is implied.
#include <benchmark/benchmark.h>

#include "nn/constant_network.hpp"
#include "nn/graph_macs.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/model_bundle.hpp"
#include "nn/networks/network_runner.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"
#include "uno/image.hpp"
#include "uno/learned_depth_prior.hpp"

namespace uno::nn {
namespace {

constexpr QuantParams kQ{0.05f, 0};

std::int64_t parameters(const Graph& g) {
  std::int64_t n = 0;
  for (const Layer& l : g.layers()) {
    for (int b = 0; b < 2; ++b) {
      const Weights& w = b == 0 ? l.weights : l.recurrent;
      if (w.data == nullptr) continue;
      const std::int64_t rows = l.kind == LayerKind::kGru               ? 3 * l.units
                                : l.kind == LayerKind::kDepthwiseConv2d ? g.tensor(l.inputs[0]).shape.c
                                                                        : g.tensor(l.output).shape.c;
      const Shape in = g.tensor(l.inputs[0]).shape;
      const std::int64_t k2 = std::int64_t{l.conv.kernel} * l.conv.kernel;
      std::int64_t per_row = in.elements();
      if (l.kind == LayerKind::kConv2d) per_row = k2 * in.c;
      if (l.kind == LayerKind::kDepthwiseConv2d) per_row = k2;
      if (l.kind == LayerKind::kGru && b == 1) per_row = l.units;
      n += rows * (per_row + 1);
    }
  }
  return n;
}

void run_network(benchmark::State& state, const NetworkSpec& spec) {
  test::ConstantNetwork net(spec, kQ);
  NetworkRunner runner;
  if (!runner.configure(spec, net.values()).ok()) {
    state.SkipWithError("network does not configure");
    return;
  }
  for (auto _ : state) {
    benchmark::DoNotOptimize(runner.invoke());
    benchmark::ClobberMemory();
  }
  state.counters["MACs"] = static_cast<double>(graph_macs(runner.graph()));
  state.counters["params"] = static_cast<double>(parameters(runner.graph()));
}

void BM_Encoder_128x96(benchmark::State& s) { run_network(s, networks::encoder_spec(96, 128)); }
void BM_PairCorrelation_16x12(benchmark::State& s) { run_network(s, networks::pair_correlation_spec(12, 16)); }
void BM_LearnedExpert_16x12(benchmark::State& s) { run_network(s, networks::pose_expert_spec(1, 12, 16)); }
void BM_Gate_16x12_N5(benchmark::State& s) { run_network(s, networks::gate_spec(5, 12, 16)); }
void BM_GraphScorer(benchmark::State& s) { run_network(s, networks::graph_scorer_spec()); }
void BM_DepthPrior_160x120(benchmark::State& s) { run_network(s, networks::depth_prior_spec(120, 160)); }

// LearnedDepthPrior::load on a 640 x 480 keyframe.
void BM_LearnedDepthPrior_VGA_keyframe(benchmark::State& state) {
  test::ConstantNetwork depth(networks::depth_prior_spec(96, 128), kQ);
  depth.set_input_quant(0, kImageInputQuant);
  const BundleNetwork network{&depth.spec(), &depth.values()};
  std::vector<std::uint8_t> bytes;
  if (!write_model_bundle(0, {&network, 1}, bytes).ok()) {
    state.SkipWithError("the depth network does not write");
    return;
  }
  auto model = uno::Model::from_bytes(bytes, "zero weights");
  if (!model) {
    state.SkipWithError("the model does not load");
    return;
  }
  auto prior = LearnedDepthPrior::create(**model, 640, 480);
  if (!prior) {
    state.SkipWithError("the learned depth prior does not configure");
    return;
  }
  Image image(640, 480);
  const Frame frame{0, 0, image.view()};
  for (auto _ : state) {
    benchmark::DoNotOptimize((*prior)->load(frame));
    benchmark::ClobberMemory();
  }
}
void BM_Encoder_KITTI_200x56(benchmark::State& s) { run_network(s, networks::encoder_spec(56, 200)); }

BENCHMARK(BM_Encoder_128x96);
BENCHMARK(BM_PairCorrelation_16x12);
BENCHMARK(BM_LearnedExpert_16x12);
BENCHMARK(BM_Gate_16x12_N5);
BENCHMARK(BM_GraphScorer);
BENCHMARK(BM_DepthPrior_160x120);
BENCHMARK(BM_LearnedDepthPrior_VGA_keyframe);
BENCHMARK(BM_Encoder_KITTI_200x56);

}  // namespace
}  // namespace uno::nn
