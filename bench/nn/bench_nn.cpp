// Time and MAC count of the int8 engine's layers on representative shapes
// (an encoder on a 160 x 120 grey image: KITTI-like frames downsampled 4x)
// and of the whole test network. MACs: multiply-accumulates per invoke.
#include <cstdint>
#include <functional>
#include <vector>

#include <benchmark/benchmark.h>

#include "nn/graph_macs.hpp"
#include "nn/kernels/kernels.hpp"
#include "nn/random_model.hpp"
#include "nn/test_network.hpp"
#if UNO_NN_HAVE_AVX2
#include "nn/kernels/avx2/conv.hpp"
#include "nn/kernels/avx2/correlation.hpp"
#endif

namespace uno::nn {
namespace {

constexpr QuantParams kActQuant{0.02f, -10};

// Builds the one-layer graph with build(g, weights, input) and times invoke().
void run_layer(benchmark::State& state, std::int64_t macs,
               const std::function<std::int32_t(Graph&, test::RandomWeights&)>& build) {
  test::RandomWeights rw(7);
  Graph g;
  g.mark_output(build(g, rw));
  Interpreter interp;
  if (!g.status().ok() || !interp.configure(g).ok()) {
    state.SkipWithError("graph does not configure");
    return;
  }
  for (const std::int32_t t : g.inputs()) test::fill_random(interp.tensor(t), rw.prng(), -127, 127);
  for (auto _ : state) {
    benchmark::DoNotOptimize(interp.invoke());
    benchmark::ClobberMemory();
  }
  state.counters["MACs"] = static_cast<double>(macs);
  state.counters["MAC/s"] = benchmark::Counter(static_cast<double>(macs),
                                               benchmark::Counter::kIsIterationInvariantRate);
  state.counters["arena_B"] = static_cast<double>(interp.arena_bytes());
}

void conv(benchmark::State& state, Shape in, std::int32_t out_c, ConvGeometry geo) {
  const std::int32_t ho = window_output_extent(in.h, geo.kernel, geo.stride, geo.pad);
  const std::int32_t wo = window_output_extent(in.w, geo.kernel, geo.stride, geo.pad);
  const std::int64_t macs = std::int64_t{ho} * wo * out_c * geo.kernel * geo.kernel * in.c;
  run_layer(state, macs, [&](Graph& g, test::RandomWeights& rw) {
    const auto x = g.add_input(in, kActQuant);
    const auto taps = static_cast<std::size_t>(geo.kernel * geo.kernel * in.c);
    return g.add_conv2d(x, out_c, geo, Activation::kRelu, rw.make(static_cast<std::size_t>(out_c), taps, 0.01f, 100),
                        QuantParams{test::output_scale_for(taps, kActQuant.scale, 0.01f), -128});
  });
}

void BM_Conv3x3Stride2_160x120x1_to16(benchmark::State& s) { conv(s, Shape{120, 160, 1}, 16, ConvGeometry{3, 2, 1}); }
void BM_Conv3x3Stride2_80x60x16_to32(benchmark::State& s) { conv(s, Shape{60, 80, 16}, 32, ConvGeometry{3, 2, 1}); }
void BM_Conv3x3_40x30x32_to32(benchmark::State& s) { conv(s, Shape{30, 40, 32}, 32, ConvGeometry{3, 1, 1}); }
void BM_Conv1x1_40x30x32_to64(benchmark::State& s) { conv(s, Shape{30, 40, 32}, 64, ConvGeometry{1, 1, 0}); }

void BM_Depthwise3x3_40x30x32(benchmark::State& state) {
  const Shape in{30, 40, 32};
  run_layer(state, std::int64_t{30} * 40 * 32 * 9, [&](Graph& g, test::RandomWeights& rw) {
    const auto x = g.add_input(in, kActQuant);
    return g.add_depthwise_conv2d(x, ConvGeometry{3, 1, 1}, Activation::kRelu6, rw.make(32, 9, 0.01f, 100),
                                  QuantParams{test::output_scale_for(9, kActQuant.scale, 0.01f), -128});
  });
}

void BM_Linear_512_to128(benchmark::State& state) {
  run_layer(state, std::int64_t{512} * 128, [&](Graph& g, test::RandomWeights& rw) {
    const auto x = g.add_input(Shape{1, 1, 512}, kActQuant);
    return g.add_linear(x, 128, Activation::kNone, rw.make(128, 512, 0.01f, 100),
                        QuantParams{test::output_scale_for(512, kActQuant.scale, 0.01f), 0});
  });
}

// The experts' input: the correlation volume of two 1/8-resolution maps, +-3 px.
void BM_Correlation_40x30x32_d3(benchmark::State& state) {
  run_layer(state, std::int64_t{30} * 40 * 49 * 32, [&](Graph& g, test::RandomWeights&) {
    const auto a = g.add_input(Shape{30, 40, 32}, kActQuant);
    const auto b = g.add_input(Shape{30, 40, 32}, kActQuant);
    return g.add_correlation(a, b, 3, QuantParams{0.02f * 0.02f * 5461.0f * 3.0f / 127.0f / 5.6f, 0});
  });
}

void BM_Gru_128_to64(benchmark::State& state) {
  run_layer(state, std::int64_t{3} * 64 * (128 + 64), [&](Graph& g, test::RandomWeights& rw) {
    const auto x = g.add_input(Shape{1, 1, 128}, kActQuant);
    const auto h = g.add_input(Shape{1, 1, 64}, kGruStateQuant);
    return g.add_gru(x, h, 64, GruWeights{rw.make(192, 128, 0.002f, 0), rw.make(192, 64, 0.005f, 0)});
  });
}

void BM_MaxPool2x2_80x60x16(benchmark::State& state) {
  run_layer(state, 0, [&](Graph& g, test::RandomWeights&) {
    return g.add_max_pool(g.add_input(Shape{60, 80, 16}, kActQuant), PoolGeometry{2, 2, 0});
  });
}

void BM_GlobalAverage_40x30x64(benchmark::State& state) {
  run_layer(state, 0, [&](Graph& g, test::RandomWeights&) {
    return g.add_global_average_pool(g.add_input(Shape{30, 40, 64}, kActQuant), QuantParams{0.002f, 0});
  });
}

// The 15-layer network of tests/nn on a 40 x 32 image.
void BM_TestNetwork(benchmark::State& state) {
  const test::TestNetwork net(1);
  Interpreter interp;
  if (!interp.configure(net.graph()).ok()) {
    state.SkipWithError("network does not configure");
    return;
  }
  Prng prng(3);
  test::fill_random(interp.tensor(net.image()), prng);
  for (auto _ : state) benchmark::DoNotOptimize(interp.invoke());
  const auto macs = static_cast<double>(graph_macs(net.graph()));
  state.counters["MACs"] = macs;
  state.counters["MAC/s"] = benchmark::Counter(macs, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["arena_B"] = static_cast<double>(interp.arena_bytes());
}

// The scalar reference against its SIMD twin, called directly (arg 0:
// reference, 1: AVX2), to show what the twin pays.
struct KernelData {
  explicit KernelData(Shape in_shape, std::int32_t out_c, std::int32_t k)
      : in(static_cast<std::size_t>(in_shape.elements())) {
    Prng prng(5);
    test::fill_random(in, prng);
    weights.resize(static_cast<std::size_t>(out_c * k * k * in_shape.c));
    test::fill_random(weights, prng, -127, 127);
    multipliers.assign(static_cast<std::size_t>(out_c), quantize_multiplier(1.0 / 4096.0));
  }
  std::vector<std::int8_t> in;
  std::vector<std::int8_t> weights;
  std::vector<QuantizedMultiplier> multipliers;
};

void conv_kernel(benchmark::State& state, Shape in_shape, std::int32_t out_c, ConvGeometry g) {
  KernelData d(in_shape, out_c, g.kernel);
  const Shape out_shape{window_output_extent(in_shape.h, g.kernel, g.stride, g.pad),
                        window_output_extent(in_shape.w, g.kernel, g.stride, g.pad), out_c};
  std::vector<std::int8_t> out(static_cast<std::size_t>(out_shape.elements()));
  const Int8In in{d.in.data(), in_shape, 3};
  const ChannelRequant rq{d.multipliers.data(), 0, ActivationRange{}};
  const Int8Out o{out.data(), out_shape};
  for (auto _ : state) {
#if UNO_NN_HAVE_AVX2
    if (state.range(0) == 1) {
      avx2::conv2d(in, d.weights.data(), nullptr, g, rq, o);
      continue;
    }
#endif
    reference::conv2d(in, d.weights.data(), nullptr, g, rq, o);
  }
  const double macs = static_cast<double>(out_shape.elements()) * g.kernel * g.kernel * in_shape.c;
  state.counters["MACs"] = macs;
  state.counters["MAC/s"] = benchmark::Counter(macs, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_KernelConv3x3_40x30x32_to32(benchmark::State& s) {
  conv_kernel(s, Shape{30, 40, 32}, 32, ConvGeometry{3, 1, 1});
}
void BM_KernelConv3x3s2_80x60x16_to32(benchmark::State& s) {
  conv_kernel(s, Shape{60, 80, 16}, 32, ConvGeometry{3, 2, 1});
}
void BM_KernelConv1x1_40x30x32_to64(benchmark::State& s) {
  conv_kernel(s, Shape{30, 40, 32}, 64, ConvGeometry{1, 1, 0});
}

void BM_KernelCorrelation_40x30x32_d3(benchmark::State& state) {
  const Shape shape{30, 40, 32};
  KernelData a(shape, 1, 1);
  KernelData b(Shape{30, 40, 32}, 1, 1);
  b.in.assign(a.in.rbegin(), a.in.rend());
  const Shape out_shape{30, 40, 49};
  std::vector<std::int8_t> out(static_cast<std::size_t>(out_shape.elements()));
  const QuantizedMultiplier m = quantize_multiplier(1.0 / 8192.0);
  for (auto _ : state) {
#if UNO_NN_HAVE_AVX2
    if (state.range(0) == 1) {
      avx2::correlation(Int8In{a.in.data(), shape, 1}, Int8In{b.in.data(), shape, -2}, 3, m, 0,
                        Int8Out{out.data(), out_shape});
      continue;
    }
#endif
    reference::correlation(Int8In{a.in.data(), shape, 1}, Int8In{b.in.data(), shape, -2}, 3, m, 0,
                           Int8Out{out.data(), out_shape});
  }
  const double macs = 30.0 * 40 * 49 * 32;
  state.counters["MACs"] = macs;
  state.counters["MAC/s"] = benchmark::Counter(macs, benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_KernelConv3x3_40x30x32_to32)->Arg(0)->Arg(1);
BENCHMARK(BM_KernelConv3x3s2_80x60x16_to32)->Arg(0)->Arg(1);
BENCHMARK(BM_KernelConv1x1_40x30x32_to64)->Arg(0)->Arg(1);
BENCHMARK(BM_KernelCorrelation_40x30x32_d3)->Arg(0)->Arg(1);
BENCHMARK(BM_Conv3x3Stride2_160x120x1_to16);
BENCHMARK(BM_Conv3x3Stride2_80x60x16_to32);
BENCHMARK(BM_Conv3x3_40x30x32_to32);
BENCHMARK(BM_Conv1x1_40x30x32_to64);
BENCHMARK(BM_Depthwise3x3_40x30x32);
BENCHMARK(BM_Linear_512_to128);
BENCHMARK(BM_Correlation_40x30x32_d3);
BENCHMARK(BM_Gru_128_to64);
BENCHMARK(BM_MaxPool2x2_80x60x16);
BENCHMARK(BM_GlobalAverage_40x30x64);
BENCHMARK(BM_TestNetwork);

}  // namespace
}  // namespace uno::nn
