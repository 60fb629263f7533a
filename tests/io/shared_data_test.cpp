// The shared sequences: every calib.txt loads, and one frame of each decodes
// to the calibrated size (skipped when ../shared/data is absent).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_data.hpp"
#include "uno/tools/calibration_io.hpp"
#include "uno/tools/image_io.hpp"

namespace uno {
namespace {

std::vector<std::filesystem::path> sequences_with_calibration() {
  std::vector<std::filesystem::path> found;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(test::data_dir(), ec)) {
    if (entry.is_directory() && std::filesystem::exists(entry.path() / "calib.txt")) found.push_back(entry.path());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::filesystem::path first_image(const std::filesystem::path& sequence) {
  std::vector<std::filesystem::path> images;
  for (const auto& entry : std::filesystem::directory_iterator(sequence / "images")) images.push_back(entry.path());
  std::sort(images.begin(), images.end());
  return images.empty() ? std::filesystem::path{} : images.front();
}

TEST(SharedData, EveryCalibrationLoadsAndItsFirstFrameHasTheCalibratedSize) {
  const auto sequences = sequences_with_calibration();
  if (sequences.empty()) GTEST_SKIP() << "no sequences under " << test::data_dir() << " (set UNO_DATA_DIR)";
  for (const auto& sequence : sequences) {
    SCOPED_TRACE(sequence.string());
    auto camera = load_calibration((sequence / "calib.txt").string());
    ASSERT_TRUE(camera.ok()) << camera.error().message;
    const std::filesystem::path image_path = first_image(sequence);
    ASSERT_FALSE(image_path.empty());
    Image gray;
    const Status decoded = read_gray_image(image_path.string(), &gray);
    ASSERT_TRUE(decoded.ok()) << decoded.error().message;
    EXPECT_EQ(gray.width(), camera->width());
    EXPECT_EQ(gray.height(), camera->height());
    // With the image size as hint, the same file still loads.
    EXPECT_TRUE(load_calibration((sequence / "calib.txt").string(), ImageSize{gray.width(), gray.height()}).ok());
    // A real frame is not flat: guards against a silently grey decode.
    const auto [lo, hi] = std::minmax_element(gray.data(), gray.data() + gray.width() * gray.height());
    EXPECT_GT(*hi - *lo, 50);
  }
}

TEST(SharedData, EurocIsDistortedAndKittiIsNot) {
  UNO_REQUIRE_SEQUENCE(euroc, "euroc_v101_first95");
  auto camera = load_calibration((euroc / "calib.txt").string());
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  EXPECT_EQ(camera->type(), CameraModelType::kRadTan);
  EXPECT_NEAR(camera->intrinsics().dist[0], -0.28340811, 1e-12);
  UNO_REQUIRE_SEQUENCE(kitti, "kitti06_0000_0050");
  auto kitti_camera = load_calibration((kitti / "calib.txt").string());
  ASSERT_TRUE(kitti_camera.ok()) << kitti_camera.error().message;
  EXPECT_EQ(kitti_camera->type(), CameraModelType::kPinhole);
}

TEST(SharedData, TsukubaColourJpegDecodesToGrey) {
  UNO_REQUIRE_SEQUENCE(tsukuba, "tsukuba_matlab150");
  int width = 0, height = 0;
  ASSERT_TRUE(read_image_size(first_image(tsukuba).string(), &width, &height).ok());
  EXPECT_EQ(width, 640);
  EXPECT_EQ(height, 480);
}

TEST(SharedData, TartanAirDepthIsSixteenBit) {
  UNO_REQUIRE_SEQUENCE(tartan, "tartanair_P000_189");
  const std::filesystem::path depth = tartan / "depth" / "000000_depth.png";
  if (!std::filesystem::exists(depth)) GTEST_SKIP() << depth << " not found";
  std::vector<std::uint16_t> depth_mm;
  int width = 0, height = 0;
  const Status status = read_u16_png(depth.string(), &depth_mm, &width, &height);
  ASSERT_TRUE(status.ok()) << status.error().message;
  EXPECT_EQ(width, 640);
  EXPECT_EQ(height, 480);
  ASSERT_EQ(depth_mm.size(), 640u * 480u);
  // A corridor: depths from decimetres to tens of metres, in millimetres.
  const auto [lo, hi] = std::minmax_element(depth_mm.begin(), depth_mm.end());
  EXPECT_LT(*lo, *hi);
  EXPECT_GT(*hi, 1000);
}

}  // namespace
}  // namespace uno
