// The production networks (encoder with its GRU, pair correlation, a
// learned pose expert, the gate, the graph scorer and the depth prior) at
// their run-time shapes, with seeded pseudo-random weights and inputs: the
// hash of their int8 outputs is pinned, so qemu-aarch64 and qemu-arm (the
// `golden` and `cross` labels) check that every kernel the UNO model uses
// gives the bits x86-64 gives. SIMD paths are compared with the scalar ones in
// test_simd_kernels.cpp; this is the whole-network check.
#include <algorithm>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "nn/constant_network.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/network_runner.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"

namespace uno::nn {
namespace {

// The encoder's input for a 640 x 480 camera and its feature map.
constexpr std::int32_t kEncoderH = 96;
constexpr std::int32_t kEncoderW = 128;
constexpr std::int32_t kFeatureH = 12;
constexpr std::int32_t kFeatureW = 16;
constexpr std::int32_t kLearnedExperts = 5;
constexpr std::uint64_t kFnvOffset = 1469598103934665603ull;

std::uint64_t fnv1a(std::span<const std::int8_t> bytes, std::uint64_t h) {
  for (const std::int8_t b : bytes) h = (h ^ static_cast<std::uint8_t>(b)) * 1099511628211ull;
  return h;
}

struct NetworkHash {
  std::uint64_t hash = kFnvOffset;
  std::size_t values = 0;
  std::size_t distinct_values = 0;  // across all outputs: a run that did work has several
};

// Runs the network `frames` times on fresh random inputs (a recurrent
// state carries over as the model carries it) and hashes every output.
NetworkHash run_network(const NetworkSpec& spec, std::uint64_t seed, int frames = 2) {
  test::ConstantNetwork net(spec, QuantParams{0.05f, 0});
  Prng prng(seed);
  net.randomise(prng);
  NetworkRunner runner;
  EXPECT_TRUE(runner.configure(spec, net.values()).ok()) << spec.name;
  NetworkHash out;
  std::vector<bool> seen(256, false);
  for (int f = 0; f < frames; ++f) {
    for (std::int32_t i = 0; i < spec.input_count; ++i) {
      for (auto& v : runner.input(i)) v = static_cast<std::int8_t>(static_cast<std::int32_t>(prng.uniform(255)) - 127);
    }
    EXPECT_TRUE(runner.invoke().ok()) << spec.name;
    for (std::int32_t o = 0; o < spec.output_count; ++o) {
      out.hash = fnv1a(runner.output(o), out.hash);
      out.values += runner.output(o).size();
      for (const std::int8_t v : runner.output(o)) seen[static_cast<std::uint8_t>(v)] = true;
    }
  }
  for (const bool s : seen) out.distinct_values += s ? 1 : 0;
  return out;
}

void expect_hash(const NetworkSpec& spec, std::uint64_t seed, std::uint64_t expected) {
  const NetworkHash h = run_network(spec, seed);
  std::printf("[ golden ] %s %016llx (%zu distinct int8 values)\n", spec.name, static_cast<unsigned long long>(h.hash),
              h.distinct_values);
  EXPECT_EQ(h.hash, expected) << spec.name;
  EXPECT_GE(h.distinct_values, std::min<std::size_t>(3, h.values))
      << spec.name << ": the outputs barely vary, the hash checks little";
}

// Recorded on x86-64 (AVX2 kernels); aarch64 and armhf must agree.
TEST(NetworkGolden, EveryProductionNetworkGivesTheSameBitsOnEveryArchitecture) {
  expect_hash(networks::encoder_spec(kEncoderH, kEncoderW), 1, 0x10be1267086eff9aull);
  expect_hash(networks::pair_correlation_spec(kFeatureH, kFeatureW), 2, 0xa1d9b181fa7a8594ull);
  expect_hash(networks::pose_expert_spec(1, kFeatureH, kFeatureW), 3, 0x246dd86bf071849dull);
  expect_hash(networks::gate_spec(kLearnedExperts, kFeatureH, kFeatureW), 4, 0x6fe6c85f0035db7full);
  expect_hash(networks::graph_scorer_spec(), 5, 0x9a514a00c534848full);
  expect_hash(networks::depth_prior_spec(120, 160), 6, 0x8bdf635ff2aef8ccull);
}

}  // namespace
}  // namespace uno::nn
