// Regression tests for what the fuzz targets (tests/fuzz) found in the
// parsers of src/io and the configuration keys: each input that crashed or
// hit undefined behaviour, now a defined error. (The camera buffers' finding
// is tests/capture/grey_conversion_test.cpp's.)
#include <gtest/gtest.h>

#include "config_text.hpp"
#include "support/test_data.hpp"
#include "uno/tools/odometry_config_io.hpp"

namespace uno::test {
namespace {

// fuzz_odometry_config: a ransac_seed of -1, .nan or 1e300 was converted to
// std::uint64_t, which is undefined (UBSan: "outside the range of
// representable values"), and 3.7 was silently truncated.
TEST(FuzzFindings, RansacSeedOutsideTheUnsignedRangeIsRefused) {
  const ScratchDir dir("fuzz-findings");
  for (const char* text : {"ransac_seed: -1\n", "ransac_seed: .nan\n", "ransac_seed: -.inf\n", "ransac_seed: .inf\n",
                           "ransac_seed: 1e300\n", "ransac_seed: 3.7\n", "ransac_seed: seven\n"}) {
    auto config = load_config_text(dir, text);
    ASSERT_FALSE(config.ok()) << text;
    EXPECT_NE(config.error().message.find("'ransac_seed' must be an integer"), std::string::npos)
        << text << config.error().message;
  }
  for (const auto& [text, seed] :
       {std::pair{"ransac_seed: 0\n", 0ull}, std::pair{"ransac_seed: 24301\n", 24301ull},
        std::pair{"ransac_seed: 2147483647\n", 2147483647ull}, std::pair{"ransac_seed: 5.0e9\n", 5000000000ull}}) {
    auto config = load_config_text(dir, text);
    ASSERT_TRUE(config.ok()) << text << config.error().message;
    EXPECT_EQ(config->ransac_seed, seed) << text;
  }
}

// fuzz_odometry_config / fuzz_calibration: OpenCV 4.6's YAML parser looped
// forever on these (kept as seeds in tests/fuzz/corpus, *opencv_hang_fixed.yaml):
// a stray '%' line, document markers after the first key, a '-' line that
// is no sequence item. uno's own reader (src/io/yaml_file.hpp), which
// replaced OpenCV's, refuses them naming the line; tests/io/yaml_file_test.cpp
// has the later shapes.
TEST(FuzzFindings, YamlThatHangsOpenCvIsRefusedWithItsLine) {
  const ScratchDir dir("fuzz-findings");
  const std::string config_hang =
      "-------\xd9\xd2-----\n-----\nfa\xad"
      "3e:";
  auto config = load_config_text(dir, config_hang);
  ASSERT_FALSE(config.ok());
  EXPECT_NE(config.error().message.find(":1: unsupported YAML"), std::string::npos) << config.error().message;
  auto directive = load_config_text(dir, "%YAMcam0:\n  T_cam_L: 1.0\n---\nrate_hz: 20\n");
  ASSERT_FALSE(directive.ok());
  EXPECT_NE(directive.error().message.find(":1: unsupported YAML"), std::string::npos) << directive.error().message;
  auto late_marker = load_config_text(dir, "max_features: 300\n---\n");
  ASSERT_FALSE(late_marker.ok());
  EXPECT_NE(late_marker.error().message.find(":2: unsupported YAML"), std::string::npos) << late_marker.error().message;
  // The smallest of the CI fuzz run's finding (opencv_hang2_fixed.yaml).
  auto dash = load_config_text(dir, " -x\n-\n-\n");
  ASSERT_FALSE(dash.ok());
  EXPECT_NE(dash.error().message.find(":1: unsupported YAML"), std::string::npos) << dash.error().message;
  EXPECT_TRUE(load_config_text(dir, "%YAML 1.2\n---\nmax_features: 300\n").ok());
}

}  // namespace
}  // namespace uno::test
