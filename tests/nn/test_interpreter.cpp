// The interpreter on a whole network: int8 against the float reference end
// to end, no heap allocation in invoke(), the same bits run after run, and
// an arena smaller than the sum of its tensors.
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "test_network.hpp"

namespace uno::nn {
namespace {

// End to end the int8 path carries the quantisation error of every layer
// (and the float path none), so the bound is wider than one layer's 0.5 LSB.
constexpr double kEndToEndToleranceLsb = 2.5;  // measured worst 1.6 (6 seeds)

std::uint64_t fnv1a(std::span<const std::int8_t> bytes, std::uint64_t h = 1469598103934665603ull) {
  for (const std::int8_t b : bytes) h = (h ^ static_cast<std::uint8_t>(b)) * 1099511628211ull;
  return h;
}

struct FrameOutputs {
  std::vector<std::int8_t> descriptor;
  std::vector<std::int8_t> state;
};

// Three frames: the GRU state of each feeds the next.
FrameOutputs run_frames(Interpreter& interp, const test::TestNetwork& net, std::uint64_t seed) {
  Prng prng(seed);
  std::vector<std::int8_t> state(interp.tensor(net.state()).size(), 0);
  for (int frame = 0; frame < 3; ++frame) {
    test::fill_random(interp.tensor(net.image()), prng);
    std::copy(state.begin(), state.end(), interp.tensor(net.state()).begin());
    EXPECT_TRUE(interp.invoke().ok());
    const auto h = interp.tensor(net.next_state());
    std::copy(h.begin(), h.end(), state.begin());
  }
  const auto d = interp.tensor(net.descriptor());
  return {{d.begin(), d.end()}, state};
}

TEST(Interpreter, EndToEndInt8MatchesFloat) {
  double worst_descriptor = 0.0;
  double worst_state = 0.0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const test::TestNetwork net(seed);
    ASSERT_TRUE(net.graph().status().ok()) << net.graph().status().what;
    Interpreter q;
    FloatRunner f;
    ASSERT_TRUE(q.configure(net.graph()).ok());
    ASSERT_TRUE(f.configure(net.graph()).ok());
    Prng prng(seed * 31);
    test::fill_random(q.tensor(net.image()), prng);
    for (auto& v : q.tensor(net.state()))
      v = static_cast<std::int8_t>(static_cast<std::int32_t>(prng.uniform(200)) - 100);
    dequantize(q.tensor(net.image()), net.graph().tensor(net.image()).quant, f.tensor(net.image()));
    dequantize(q.tensor(net.state()), kGruStateQuant, f.tensor(net.state()));
    ASSERT_TRUE(q.invoke().ok());
    f.invoke();
    for (const std::int32_t t : {net.descriptor(), net.next_state()}) {
      const QuantParams p = net.graph().tensor(t).quant;
      double worst = 0.0;
      for (std::size_t i = 0; i < q.tensor(t).size(); ++i) {
        // Beyond the calibrated range is saturation, not quantisation error.
        const double ref = std::fmin(std::fmax(static_cast<double>(f.tensor(t)[i]), p.scale * (-128.0 - p.zero_point)),
                                     p.scale * (127.0 - p.zero_point));
        const double err = std::fabs(p.scale * (q.tensor(t)[i] - p.zero_point) - ref) / p.scale;
        worst = std::fmax(worst, err);
      }
      (t == net.descriptor() ? worst_descriptor
                             : worst_state) = std::fmax(t == net.descriptor() ? worst_descriptor : worst_state, worst);
    }
  }
  std::printf("[ int8 vs float ] 15-layer network: max %.3f LSB (linear output), %.3f LSB (GRU state)\n",
              worst_descriptor, worst_state);
  EXPECT_LE(worst_descriptor, kEndToEndToleranceLsb);
  EXPECT_LE(worst_state, kEndToEndToleranceLsb);
}

TEST(Interpreter, InvokeAllocatesNothing) {
  const test::TestNetwork net(3);
  Interpreter interp;
  ASSERT_TRUE(interp.configure(net.graph()).ok());
  Prng prng(5);
  test::fill_random(interp.tensor(net.image()), prng);
  const std::size_t before = uno::test::allocation_count();
  for (int i = 0; i < 3; ++i) ASSERT_TRUE(interp.invoke().ok());
  EXPECT_EQ(uno::test::allocation_count() - before, 0u);
}

// Same inputs -> same bits, in one interpreter run after run and in a
// second one; and the bits themselves, so another architecture (qemu) is
// checked against this one.
TEST(Interpreter, DeterministicAcrossRunsAndInstances) {
  const test::TestNetwork net(4);
  Interpreter a;
  Interpreter b;
  ASSERT_TRUE(a.configure(net.graph()).ok());
  ASSERT_TRUE(b.configure(net.graph()).ok());
  const FrameOutputs first = run_frames(a, net, 9);
  const FrameOutputs again = run_frames(a, net, 9);
  const FrameOutputs other = run_frames(b, net, 9);
  EXPECT_EQ(first.descriptor, again.descriptor);
  EXPECT_EQ(first.state, again.state);
  EXPECT_EQ(first.descriptor, other.descriptor);
  EXPECT_EQ(first.state, other.state);
  const std::uint64_t hash = fnv1a(first.state, fnv1a(first.descriptor));
  std::printf("[ determinism ] output hash %016llx\n", static_cast<unsigned long long>(hash));
  // Recorded on x86-64. Weights come from the portable Prng and the integer
  // path has no platform-dependent step, so aarch64 and armhf must agree.
  EXPECT_EQ(hash, 0xe93b97f1074a1352ull);
  EXPECT_NE(first.state, std::vector<std::int8_t>(first.state.size(), 0));  // the run did work
}

TEST(Interpreter, ArenaReusesDeadTensors) {
  const test::TestNetwork net(2);
  Interpreter interp;
  ASSERT_TRUE(interp.configure(net.graph()).ok());
  std::size_t total = 0;
  for (const TensorDesc& t : net.graph().tensors()) total += static_cast<std::size_t>(t.shape.elements());
  std::printf("[ arena ] %zu bytes for %zu bytes of tensors\n", interp.arena_bytes(), total);
  EXPECT_LT(interp.arena_bytes(), total * 3 / 4);
  // A layer's output never shares bytes with its inputs.
  for (const Layer& layer : net.graph().layers()) {
    const std::size_t o0 = interp.tensor_offset(layer.output);
    const std::size_t o1 = o0 + interp.tensor(layer.output).size();
    for (std::int32_t k = 0; k < layer.input_count; ++k) {
      const std::int32_t t = layer.inputs[static_cast<std::size_t>(k)];
      const std::size_t i0 = interp.tensor_offset(t);
      EXPECT_TRUE(i0 + interp.tensor(t).size() <= o0 || o1 <= i0);
    }
  }
}

}  // namespace
}  // namespace uno::nn
