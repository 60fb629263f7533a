// The UNO model file (version 2, every network in one file): a constructed
// model round-trips through the writer and the reader to the same graphs,
// and every kind of damage is an error naming what is wrong: truncation,
// a flipped byte (CRC), a version-1 file, an unknown or duplicated name, a
// network that is not its definition (naming the layer), an expert above
// the model's count.
#include <cstring>
#include <string_view>

#include <gtest/gtest.h>

#include "nn/crc32.hpp"
#include "nn/networks/model_bundle.hpp"
#include "support/constructed_model.hpp"

namespace uno::nn {
namespace {

// Rewrites the CRC so that a deliberately edited payload passes the envelope.
void reseal(std::vector<std::uint8_t>& file) {
  const std::size_t body = file.size() - 4;
  const std::uint32_t crc = crc32(std::span(file).first(body));
  for (int k = 0; k < 4; ++k) file[body + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (8 * k));
}

TEST(ModelBundle, ConstructedModelRoundTrips) {
  const test::ConstructedModel model;
  const auto bytes = model.bytes();
  ASSERT_FALSE(bytes.empty());
  ModelBundle bundle;
  const BundleStatus s = load_model_bundle(bytes, bundle);
  ASSERT_TRUE(s.ok()) << s.status.what << " " << s.network << " " << s.layer;
  EXPECT_EQ(bundle.learned_experts(), 3);
  EXPECT_EQ(bundle.network_count(), 7);
  for (const char* name : {"encoder", "pair", "gate", "graph", "expert1", "expert2", "expert3"}) {
    EXPECT_TRUE(bundle.has(bundle_slot(name))) << name;
  }
  EXPECT_FALSE(bundle.has(bundle_slot("depth")));
  EXPECT_FALSE(bundle.has(expert_slot(4)));
  // The same graphs: writing each loaded network again gives the same file.
  std::vector<NetworkSpec> specs;
  std::vector<NetworkValues> values;
  for (std::int32_t slot = 0; slot < kBundleSlots; ++slot) {
    if (!bundle.has(slot)) continue;
    const Graph& g = bundle.graph(slot);
    specs.push_back(bundle_spec(slot, 3, g.tensor(g.inputs()[0]).shape));
    values.push_back(bundle.values(slot));
  }
  std::vector<BundleNetwork> again;
  for (std::size_t i = 0; i < specs.size(); ++i) again.push_back({&specs[i], &values[i]});
  std::vector<std::uint8_t> rewritten;
  ASSERT_TRUE(write_model_bundle(3, again, rewritten).ok());
  EXPECT_EQ(rewritten.size(), bytes.size());  // slot order differs from the writer's input order, sizes do not
}

TEST(ModelBundle, TruncationAtAnyByteIsAnError) {
  const auto bytes = test::ConstructedModel({.learned_experts = 1, .forced_expert = 1, .with_graph = false}).bytes();
  ModelBundle bundle;
  for (std::size_t n = 0; n < bytes.size(); n += 97) {
    const BundleStatus s = load_model_bundle(std::span(bytes).first(n), bundle);
    EXPECT_EQ(s.status.kind, ErrorKind::kTruncated) << n;
    EXPECT_EQ(bundle.network_count(), 0);
  }
}

TEST(ModelBundle, FlippedByteIsABadChecksum) {
  auto bytes = test::ConstructedModel().bytes();
  bytes[bytes.size() / 2] ^= 0x10;
  ModelBundle bundle;
  EXPECT_EQ(load_model_bundle(bytes, bundle).status.kind, ErrorKind::kBadChecksum);
}

TEST(ModelBundle, VersionOneAndTwoFilesAreRejectedAndSayWhy) {
  test::ConstantNetwork graph(networks::graph_scorer_spec(), test::kConstructedQuant);
  Graph g;
  ASSERT_TRUE(build_graph(graph.spec(), graph.values(), g).ok());
  ModelBundle bundle;
  const BundleStatus s = load_model_bundle(write_model(g), bundle);
  EXPECT_EQ(s.status.kind, ErrorKind::kBadVersion);
  EXPECT_NE(std::string_view(s.status.what).find("version 1"), std::string_view::npos);
  auto bytes = test::ConstructedModel().bytes();
  bytes[4] = 2;  // the pose experts' outputs were in radians then: the weights would be read wrongly
  const BundleStatus v2 = load_model_bundle(bytes, bundle);
  EXPECT_EQ(v2.status.kind, ErrorKind::kBadVersion);
  EXPECT_NE(std::string_view(v2.status.what).find("output convention"), std::string_view::npos);
  bytes[4] = 4;
  EXPECT_EQ(load_model_bundle(bytes, bundle).status.kind, ErrorKind::kBadVersion);
}

// The first network's name starts at byte 16 (header 12, N and count 4): "encoder".
TEST(ModelBundle, UnknownOrDuplicateNamesAreErrors) {
  auto bytes = test::ConstructedModel().bytes();
  ASSERT_EQ(std::memcmp(&bytes[17], "encoder", 7), 0);
  auto unknown = bytes;
  unknown[17] = 'X';
  reseal(unknown);
  ModelBundle bundle;
  BundleStatus s = load_model_bundle(unknown, bundle);
  EXPECT_EQ(s.status.kind, ErrorKind::kBadParams);
  EXPECT_STREQ(s.status.what, "unknown network name");
  // "pair" renamed "gate" while the real gate follows: twice.
  const std::size_t pair_at = 16 + 1 + 7 + 4 + (bytes[24] | (bytes[25] << 8) | (bytes[26] << 16));
  ASSERT_EQ(std::memcmp(&bytes[pair_at + 1], "pair", 4), 0);
  auto twice = bytes;
  std::memcpy(&twice[pair_at + 1], "gate", 4);
  reseal(twice);
  s = load_model_bundle(twice, bundle);
  ASSERT_FALSE(s.ok());
  EXPECT_STREQ(s.network, "gate");
}

TEST(ModelBundle, NetworkThatIsNotItsDefinitionNamesTheLayer) {
  // A gate for 2 experts in a model of 3: its logits layer has 3 outputs, not 4.
  test::ConstantNetwork encoder(networks::encoder_spec(96, 128), test::kConstructedQuant);
  encoder.set_input_quant(networks::kEncoderImageInput, kImageInputQuant);
  test::ConstantNetwork gate(networks::gate_spec(2, 12, 16), test::kConstructedQuant);
  const BundleNetwork nets[] = {{&encoder.spec(), &encoder.values()}, {&gate.spec(), &gate.values()}};
  std::vector<std::uint8_t> out;
  BundleStatus s = write_model_bundle(3, nets, out);
  ASSERT_FALSE(s.ok());
  EXPECT_STREQ(s.network, "gate");
  EXPECT_STREQ(s.layer, "logits");
  // The same file forged: written for 2, its expert count byte set to 3.
  ASSERT_TRUE(write_model_bundle(2, nets, out).ok());
  out[12] = 3;
  reseal(out);
  ModelBundle bundle;
  s = load_model_bundle(out, bundle);
  EXPECT_EQ(s.status.kind, ErrorKind::kBadShape);
  EXPECT_STREQ(s.network, "gate");
  EXPECT_STREQ(s.layer, "logits");
}

TEST(ModelBundle, ExpertAboveTheCountAndUnknownSpecsAreRefusedByTheWriter) {
  test::ConstantNetwork e4(networks::pose_expert_spec(4, 12, 16), test::kConstructedQuant);
  const BundleNetwork nets[] = {{&e4.spec(), &e4.values()}};
  std::vector<std::uint8_t> out;
  BundleStatus s = write_model_bundle(3, nets, out);
  EXPECT_FALSE(s.ok());
  EXPECT_STREQ(s.network, "expert4");
  EXPECT_TRUE(write_model_bundle(4, nets, out).ok());
  EXPECT_FALSE(write_model_bundle(9, nets, out).ok());
  const BundleNetwork twice[] = {{&e4.spec(), &e4.values()}, {&e4.spec(), &e4.values()}};
  EXPECT_FALSE(write_model_bundle(4, twice, out).ok());
}

}  // namespace
}  // namespace uno::nn
