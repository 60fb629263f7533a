// OdometryConfig YAML: the bundle-adjustment switch, the depth-prior weight and map mode, the pair graph, and
// their errors.
#include "uno/tools/odometry_config_io.hpp"

#include <gtest/gtest.h>

#include "config_text.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

TEST(OdometryConfig, BundleAdjustmentSwitch) {
  const ScratchDir dir("config");
  EXPECT_TRUE(OdometryConfig{}.bundle_adjustment);
  // With a trailing comment too, as in the README's example and platform/deploy/uno.yaml.
  for (const char* off :
       {"bundle_adjustment: false\n", "bundle_adjustment: 0\n", "bundle_adjustment: false    # front-end only\n",
        "# a comment line\nbundle_adjustment: false  # false: no window BA\n"}) {
    auto config = load_config_text(dir, off);
    ASSERT_TRUE(config.ok()) << config.error().message;
    EXPECT_FALSE(config->bundle_adjustment) << off;
  }
  auto on = load_config_text(dir, "bundle_adjustment: true\nmax_features: 300\n");
  ASSERT_TRUE(on.ok()) << on.error().message;
  EXPECT_TRUE(on->bundle_adjustment);
  EXPECT_EQ(on->max_features, 300);
}

TEST(OdometryConfig, AffineRefinementSwitch) {
  const ScratchDir dir("config");
  EXPECT_TRUE(OdometryConfig{}.affine_refinement);
  auto off = load_config_text(dir, "affine_refinement: false   # frame-to-frame KLT only\n");
  ASSERT_TRUE(off.ok()) << off.error().message;
  EXPECT_FALSE(off->affine_refinement);
  auto bad = load_config_text(dir, "affine_refinement: sometimes\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("affine_refinement"), std::string::npos);
}

// A switch: its default, the other value read back, and a non-boolean refused by name.
void expect_switch(const std::string& key, bool OdometryConfig::*member, bool default_value) {
  const ScratchDir dir("config");
  EXPECT_EQ(OdometryConfig{}.*member, default_value) << key;
  auto flipped = load_config_text(dir, key + ": " + (default_value ? "false" : "true") + "  # a comment\n");
  ASSERT_TRUE(flipped.ok()) << flipped.error().message;
  EXPECT_EQ((*flipped).*member, !default_value) << key;
  auto bad = load_config_text(dir, key + ": often\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find(key), std::string::npos);
}

TEST(OdometryConfig, MarginalisationSwitch) {
  expect_switch("marginalise_keyframes", &OdometryConfig::marginalise_keyframes, false);
}

TEST(OdometryConfig, LearnedFillSwitch) { expect_switch("learned_fill", &OdometryConfig::learned_fill, false); }

TEST(OdometryConfig, WindowTermsAndPhotometricWeight) {
  const ScratchDir dir("config");
  EXPECT_EQ(OdometryConfig{}.backend, WindowTerms::kReprojection);
  auto both = load_config_text(dir, "backend: both\nphotometric_weight: 0.5\n");
  ASSERT_TRUE(both.ok()) << both.error().message;
  EXPECT_EQ(both->backend, WindowTerms::kBoth);
  EXPECT_EQ(both->photometric_weight, 0.5);
  auto photometric = load_config_text(dir, "backend: photometric\n");
  ASSERT_TRUE(photometric.ok()) << photometric.error().message;
  EXPECT_EQ(photometric->backend, WindowTerms::kPhotometric);
  auto bad = load_config_text(dir, "backend: direct\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("backend"), std::string::npos);
  auto negative = load_config_text(dir, "photometric_weight: -1\n");
  ASSERT_FALSE(negative.ok());
  EXPECT_NE(negative.error().message.find("photometric_weight"), std::string::npos);
  EXPECT_EQ(OdometryConfig{}.geometric_weight, 0.0);
  auto geometric = load_config_text(dir, "geometric_weight: 0.1\n");
  ASSERT_TRUE(geometric.ok()) << geometric.error().message;
  EXPECT_EQ(geometric->geometric_weight, 0.1);
  auto bad_geometric = load_config_text(dir, "geometric_weight: -0.1\n");
  ASSERT_FALSE(bad_geometric.ok());
  EXPECT_NE(bad_geometric.error().message.find("geometric_weight"), std::string::npos);
}

TEST(OdometryConfig, BadBundleAdjustmentValueIsAUsageErrorNamingTheKey) {
  const ScratchDir dir("config");
  auto config = load_config_text(dir, "bundle_adjustment: maybe\n");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().code, ErrorCode::kUsage);
  EXPECT_NE(config.error().message.find("bundle_adjustment"), std::string::npos);
}

TEST(OdometryConfig, DepthPriorOneMapSwitch) {
  const ScratchDir dir("config");
  EXPECT_FALSE(OdometryConfig{}.depth_prior_one_map);
  auto on = load_config_text(dir, "depth_prior_one_map: true\n");
  ASSERT_TRUE(on.ok()) << on.error().message;
  EXPECT_TRUE(on->depth_prior_one_map);
  auto bad = load_config_text(dir, "depth_prior_one_map: sometimes\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kUsage);
  EXPECT_NE(bad.error().message.find("depth_prior_one_map"), std::string::npos) << bad.error().message;
}

TEST(OdometryConfig, DepthPriorMapBlendInUnitRange) {
  const ScratchDir dir("config");
  EXPECT_EQ(OdometryConfig{}.depth_prior_map_blend, 0.0);
  auto blend = load_config_text(dir, "depth_prior_map_blend: 0.25\n");
  ASSERT_TRUE(blend.ok()) << blend.error().message;
  EXPECT_EQ(blend->depth_prior_map_blend, 0.25);
  for (const char* text :
       {"depth_prior_map_blend: 1.5\n", "depth_prior_map_blend: -0.1\n", "depth_prior_map_blend: x\n"}) {
    auto bad = load_config_text(dir, text);
    ASSERT_FALSE(bad.ok()) << text;
    EXPECT_NE(bad.error().message.find("depth_prior_map_blend"), std::string::npos) << bad.error().message;
  }
}

TEST(OdometryConfig, GraphPolicyAndSamples) {
  const ScratchDir dir("config");
  EXPECT_EQ(OdometryConfig{}.graph, GraphPolicy::kChain);
  EXPECT_EQ(OdometryConfig{}.graph_samples, 1);
  for (const GraphPolicy policy : {GraphPolicy::kChain, GraphPolicy::kDense, GraphPolicy::kGumbel}) {
    auto config = load_config_text(dir, std::string("graph: ") + to_string(policy) + "  # pairs\ngraph_samples: 7\n");
    ASSERT_TRUE(config.ok()) << config.error().message;
    EXPECT_EQ(config->graph, policy);
    EXPECT_EQ(config->graph_samples, 7);
  }
  auto bad = load_config_text(dir, "graph: 3\n");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kUsage);
  EXPECT_NE(bad.error().message.find("'graph' must be chain, dense or gumbel"), std::string::npos);
  EXPECT_FALSE(load_config_text(dir, "graph_samples: 0\n").ok());
}

TEST(OdometryConfig, DepthPriorWeight) {
  const ScratchDir dir("config");
  EXPECT_EQ(OdometryConfig{}.depth_prior_weight, 0.003);
  auto real = load_config_text(dir, "depth_prior_weight: 0.25\n");
  ASSERT_TRUE(real.ok()) << real.error().message;
  EXPECT_EQ(real->depth_prior_weight, 0.25);
  auto integer = load_config_text(dir, "depth_prior_weight: 3\n");
  ASSERT_TRUE(integer.ok()) << integer.error().message;
  EXPECT_EQ(integer->depth_prior_weight, 3.0);
  for (const char* bad : {"depth_prior_weight: -1\n", "depth_prior_weight: 1e9\n", "depth_prior_weight: heavy\n"}) {
    auto config = load_config_text(dir, bad);
    ASSERT_FALSE(config.ok()) << bad;
    EXPECT_EQ(config.error().code, ErrorCode::kUsage);
    EXPECT_NE(config.error().message.find("depth_prior_weight"), std::string::npos) << config.error().message;
  }
}

// The reader's own checks (src/io/yaml_file.hpp): a key given twice, an
// integer beyond int (OpenCV's parser kept its low 32 bits: 4294967696 was
// 400) and a syntax error name the line; none mention a library's internals.
TEST(OdometryConfig, DuplicateKeysWideIntegersAndSyntaxErrorsNameTheLine) {
  const ScratchDir dir("config");
  auto twice = load_config_text(dir, "max_features: 300\nthreads: 2\nmax_features: 400\n");
  ASSERT_FALSE(twice.ok());
  EXPECT_EQ(twice.error().code, ErrorCode::kUsage);
  EXPECT_NE(twice.error().message.find("config.yaml:3: YAML: key 'max_features' given twice (first on line 1)"),
            std::string::npos)
      << twice.error().message;
  auto wide = load_config_text(dir, "threads: 2\nmax_features: 4294967696\n");
  ASSERT_FALSE(wide.ok());
  EXPECT_NE(wide.error().message.find("config.yaml:2: 'max_features' must be an integer"), std::string::npos)
      << wide.error().message;
  auto seed = load_config_text(dir, "ransac_seed: 5000000000\n");
  ASSERT_TRUE(seed.ok()) << seed.error().message;
  EXPECT_EQ(seed->ransac_seed, 5000000000ull);
  auto syntax = load_config_text(dir, "threads: [2\n");
  ASSERT_FALSE(syntax.ok());
  EXPECT_NE(syntax.error().message.find("config.yaml:1: YAML syntax error: '[' is never closed"), std::string::npos)
      << syntax.error().message;
  auto quoted = load_config_text(dir, "experts: \"moe\"  # quoted text is text\n");
  ASSERT_TRUE(quoted.ok()) << quoted.error().message;
  EXPECT_EQ(quoted->experts, ExpertMode::kMoe);
}

}  // namespace
}  // namespace uno::test
