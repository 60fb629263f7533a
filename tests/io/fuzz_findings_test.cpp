// Regression tests for what the fuzz targets (tests/fuzz) found in the
// parsers of src/io and the configuration keys: each input that crashed or
// hit undefined behaviour, now a defined error. (The camera buffers' finding
// is tests/capture/grey_conversion_test.cpp's.)
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <vector>

#include <gtest/gtest.h>

#include "config_text.hpp"
#include "fixture_writers.hpp"
#include "support/test_data.hpp"
#include "uno/tools/image_io.hpp"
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

// The JPEG's baseline frame header (SOF0) given another size: height and
// width follow the marker, its length and the sample precision.
void set_jpeg_size(std::vector<std::uint8_t>& jpeg, int width, int height) {
  for (std::size_t i = 0; i + 8 < jpeg.size(); ++i) {
    if (jpeg[i] != 0xFF || jpeg[i + 1] != 0xC0) continue;
    jpeg[i + 5] = static_cast<std::uint8_t>(height >> 8);
    jpeg[i + 6] = static_cast<std::uint8_t>(height & 0xFF);
    jpeg[i + 7] = static_cast<std::uint8_t>(width >> 8);
    jpeg[i + 8] = static_cast<std::uint8_t>(width & 0xFF);
    return;
  }
  ADD_FAILURE() << "no SOF0 marker";
}

// fuzz_image (a timeout on the loaded machine, tests/fuzz/corpus/image/
// jpeg_huge_header_fixed.jpg): a 368-byte JPEG whose header said 14864x8968
// had a 133 MB frame allocated and cleared before the decoder ran out of
// data. A Huffman-coded JPEG spends at least a bit on each 8x8 block, so
// such a header is refused first; the most compressible real image, a
// uniform one, still decodes.
TEST(FuzzFindings, AJpegHeaderClaimingMorePixelsThanItsFileHoldsIsRefused) {
  const ScratchDir dir("fuzz-findings");
  const std::string path = (dir / "huge.jpg").string();
  ASSERT_TRUE(write_jpeg_fixture(path, 16, 16, 1, std::vector<std::uint8_t>(16 * 16, 128), 90));
  std::vector<std::uint8_t> jpeg = read_bytes(path);
  set_jpeg_size(jpeg, 14864, 8968);
  write_bytes(path, jpeg);
  Image gray;
  const Status decoded = read_gray_image(path, &gray);
  ASSERT_FALSE(decoded.ok());
  EXPECT_NE(decoded.error().message.find("truncated JPEG (14864x8968 needs at least 260352 bytes of image data, the "
                                         "file has "),
            std::string::npos)
      << decoded.error().message;
  EXPECT_EQ(gray.width(), 0);
  int width = 0, height = 0;
  EXPECT_FALSE(read_image_size(path, &width, &height).ok());

  for (const int components : {1, 3}) {
    const int side_px = 2048;
    const std::string uniform = (dir / "uniform.jpg").string();
    const std::size_t samples = static_cast<std::size_t>(side_px) * side_px * static_cast<std::size_t>(components);
    ASSERT_TRUE(write_jpeg_fixture(uniform, side_px, side_px, components, std::vector<std::uint8_t>(samples, 77), 50));
    const Status uniform_decoded = read_gray_image(uniform, &gray);
    ASSERT_TRUE(uniform_decoded.ok()) << components << ": " << uniform_decoded.error().message;
    EXPECT_EQ(gray.width(), side_px);
  }
}

}  // namespace
}  // namespace uno::test
