// The model file: CRC-32 against known vectors, write -> load round trips to
// the same bits, and every kind of damage (truncation at every byte, a
// flipped byte anywhere, a header that lies, mismatched records) is a typed
// error, never a crash.
#include <cstring>
#include <string_view>

#include <gtest/gtest.h>

#include "nn/crc32.hpp"
#include "nn/model.hpp"
#include "test_network.hpp"

namespace uno::nn {
namespace {

std::span<const std::uint8_t> as_bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Crc32, KnownVectors) {
  EXPECT_EQ(crc32(as_bytes("123456789")), 0xCBF43926u);
  EXPECT_EQ(crc32(as_bytes("")), 0x00000000u);
  EXPECT_EQ(crc32(as_bytes("a")), 0xE8B7BE43u);
  EXPECT_EQ(crc32(as_bytes("The quick brown fox jumps over the lazy dog")), 0x414FA339u);
}

// Every layer kind on small maps: a file of about a kilobyte.
class SmallModel {
 public:
  SmallModel() : rw_(21) {
    const auto x = g_.add_input(Shape{6, 6, 2}, QuantParams{0.05f, 3});
    const auto h = g_.add_input(Shape{1, 1, 5}, kGruStateQuant);
    const auto c = g_.add_conv2d(x, 4, ConvGeometry{3, 1, 1}, Activation::kRelu, rw_.make(4, 18, 0.01f, 50),
                                 QuantParams{0.02f, -128});
    const auto d = g_.add_depthwise_conv2d(c, ConvGeometry{3, 1, 1}, Activation::kRelu6, rw_.make(4, 9, 0.02f, 50),
                                           QuantParams{0.03f, -128});
    const auto mp = g_.add_max_pool(d, PoolGeometry{2, 2, 0});
    const auto ap = g_.add_average_pool(d, PoolGeometry{2, 2, 0});
    const std::int32_t parts[] = {mp, ap};
    const auto cat = g_.add_concatenation(parts, QuantParams{0.04f, -100});
    const auto corr = g_.add_correlation(mp, ap, 1, QuantParams{0.01f, -20});
    const auto pooled = g_.add_global_average_pool(corr, QuantParams{0.005f, -10});
    const auto fc = g_.add_linear(pooled, 6, Activation::kNone, rw_.make(6, 9, 0.02f, 100), QuantParams{0.01f, 0});
    const auto next = g_.add_gru(fc, h, 5, GruWeights{rw_.make(15, 6, 0.05f, 200), rw_.make(15, 5, 0.05f, 200)});
    g_.mark_output(next);
    g_.mark_output(cat);
  }
  const Graph& graph() const { return g_; }

 private:
  test::RandomWeights rw_;
  Graph g_;
};

std::vector<std::uint8_t> run_outputs(const Graph& g, std::uint64_t seed) {
  Interpreter interp;
  EXPECT_TRUE(interp.configure(g).ok());
  Prng prng(seed);
  for (const std::int32_t t : g.inputs()) test::fill_random(interp.tensor(t), prng, -127, 127);
  EXPECT_TRUE(interp.invoke().ok());
  std::vector<std::uint8_t> out;
  for (const std::int32_t t : g.outputs()) {
    for (const std::int8_t v : interp.tensor(t)) out.push_back(static_cast<std::uint8_t>(v));
  }
  return out;
}

// Rewrites the header's payload length and the checksum after an edit.
void reseal(std::vector<std::uint8_t>& file, std::size_t payload_bytes) {
  file.resize(12 + payload_bytes);
  for (int k = 0; k < 4; ++k)
    file[8 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(payload_bytes >> (8 * k));
  const std::uint32_t c = crc32(file);
  for (int k = 0; k < 4; ++k) file.push_back(static_cast<std::uint8_t>(c >> (8 * k)));
}

TEST(ModelFile, RoundTripGivesTheSameGraphAndBits) {
  for (const bool small : {true, false}) {
    const SmallModel sm;
    const test::TestNetwork net(5);
    const Graph& g = small ? sm.graph() : net.graph();
    const auto file = write_model(g);
    Model model;
    const Status s = load_model(file, model);
    ASSERT_TRUE(s.ok()) << s.what << " at " << s.index;
    EXPECT_EQ(write_model(model.graph()), file);
    EXPECT_EQ(run_outputs(model.graph(), 3), run_outputs(g, 3));
  }
}

TEST(ModelFile, TruncationAtEveryByteIsATypedError) {
  const SmallModel sm;
  const auto file = write_model(sm.graph());
  for (std::size_t n = 0; n < file.size(); ++n) {
    Model model;
    const Status s = load_model(std::span(file.data(), n), model);
    ASSERT_EQ(s.kind, ErrorKind::kTruncated) << n;
  }
  // A header that agrees with the cut (length and checksum rewritten): the
  // parser itself must find the missing field.
  const std::size_t payload = file.size() - 16;
  for (std::size_t n = 0; n < payload; ++n) {
    std::vector<std::uint8_t> cut(file.begin(), file.begin() + static_cast<std::ptrdiff_t>(12 + n));
    reseal(cut, n);
    Model model;
    const Status s = load_model(cut, model);
    ASSERT_FALSE(s.ok()) << n;
    EXPECT_TRUE(s.kind == ErrorKind::kTruncated || s.kind == ErrorKind::kCapacity) << n << ": " << s.what;
    EXPECT_EQ(model.graph().layers().size(), 0u);  // a failed load leaves no half model
  }
}

TEST(ModelFile, EveryFlippedByteIsDetected) {
  const SmallModel sm;
  const auto file = write_model(sm.graph());
  for (std::size_t i = 0; i < file.size(); ++i) {
    auto bad = file;
    bad[i] ^= 0x20;
    Model model;
    const Status s = load_model(bad, model);
    ASSERT_FALSE(s.ok()) << i;
  }
  auto longer = file;
  longer.push_back(0);
  Model model;
  EXPECT_EQ(load_model(longer, model).kind, ErrorKind::kTrailingBytes);
  auto magic = file;
  magic[0] = 'X';
  EXPECT_EQ(load_model(magic, model).kind, ErrorKind::kBadMagic);
  auto version = file;
  version[4] = 2;
  EXPECT_EQ(load_model(version, model).kind, ErrorKind::kBadVersion);
  auto crc = file;
  crc.back() ^= 1;
  EXPECT_EQ(load_model(crc, model).kind, ErrorKind::kBadChecksum);
}

// Offsets in the small model's payload: 2 + 2 inputs * 20 = 42 is the layer
// count, 44 the first record (conv: kind, activation, inputs, reserved, one
// input, four parameters, then the output shape at 44 + 4 + 4 + 16 = 68).
TEST(ModelFile, MismatchedRecordsNameWhatIsWrong) {
  const SmallModel sm;
  const auto file = write_model(sm.graph());
  const std::size_t first_record = 12 + 44;
  auto edit = [&](std::size_t offset, std::uint8_t value) {
    auto f = file;
    f[offset] = value;
    reseal(f, f.size() - 16);
    Model model;
    return load_model(f, model);
  };
  EXPECT_EQ(edit(first_record, 42).kind, ErrorKind::kBadLayerKind);
  EXPECT_EQ(edit(first_record + 1, 7).kind, ErrorKind::kBadParams);  // activation
  const Status shape = edit(first_record + 24, 5);                   // output height 6 -> 5
  EXPECT_EQ(shape.kind, ErrorKind::kBadShape);
  EXPECT_STREQ(shape.what, "recorded output shape or quantisation differs from what the layer implies");
  EXPECT_EQ(shape.index, 0);
  const Status stride = edit(first_record + 12, 0);  // stride 1 -> 0
  EXPECT_EQ(stride.kind, ErrorKind::kBadParams);
  const Status input = edit(first_record + 4, 9);  // input tensor 0 -> 9
  EXPECT_EQ(input.kind, ErrorKind::kBadTensor);
}

// Random damage behind a valid checksum: always a clean verdict, never a crash.
TEST(ModelFile, RandomCorruptionBehindAValidChecksumNeverCrashes) {
  const SmallModel sm;
  const auto file = write_model(sm.graph());
  Prng prng(99);
  int rejected = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    auto f = file;
    const int edits = 1 + static_cast<int>(prng.uniform(4));
    for (int e = 0; e < edits; ++e) {
      f[12 + prng.uniform(static_cast<std::uint32_t>(f.size() - 16))] = static_cast<std::uint8_t>(prng.uniform(256));
    }
    reseal(f, f.size() - 16);
    Model model;
    rejected += load_model(f, model).ok() ? 0 : 1;
  }
  EXPECT_GT(rejected, 100);  // most edits hit a checked field (weights and biases are free data)
}

}  // namespace
}  // namespace uno::nn
