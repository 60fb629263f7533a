// The image channels (the live view's and the MCAP file's), bytes only:
// base64 (RFC 4648 vectors), the sent image's size and box downsampling,
// the calibration scaled with the image, and texts that do not fit are
// refused rather than cut.
#include "io/live_frame.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "io/base64.hpp"
#include "io/live_frame_json.hpp"

namespace uno::io {
namespace {

std::string encode(const std::string& text) {
  std::string out(base64_length(text.size()), '?');
  const std::size_t n = base64_encode({reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, out.data());
  EXPECT_EQ(n, out.size());
  return out;
}

TEST(Base64, MatchesTheRfcVectors) {
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foob"), "Zm9vYg==");
  EXPECT_EQ(encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
}

TEST(LiveImage, FitsTheBoxKeepingTheAspect) {
  EXPECT_EQ(live_image_size(1241, 376).width, 320);
  EXPECT_EQ(live_image_size(1241, 376).height, 97);
  EXPECT_EQ(live_image_size(752, 480).width, 320);
  EXPECT_EQ(live_image_size(752, 480).height, 204);
  EXPECT_EQ(live_image_size(480, 640).width, 180);
  EXPECT_EQ(live_image_size(480, 640).height, 240);
  EXPECT_EQ(live_image_size(200, 100).width, 200) << "never enlarged";
}

TEST(LiveImage, DownsamplingAveragesEachBlock) {
  // 6x4 -> 3x2: 2x2 blocks.
  const std::vector<std::uint8_t> pixels = {0, 2, 10,  10,  100, 0,  //
                                            2, 0, 10,  11,  100, 0,  //
                                            7, 7, 255, 255, 1,   1,  //
                                            7, 7, 255, 255, 1,   2};
  std::vector<std::uint32_t> sums(6);
  std::vector<std::uint8_t> out(6);
  downsample(pixels, 6, 4, {3, 2}, sums, out);
  EXPECT_EQ(out, (std::vector<std::uint8_t>{1, 10, 50, 7, 255, 1}));
}

TEST(LiveCalibration, ScalesWithTheImageAndKeepsTheDistortion) {
  CameraIntrinsics k;
  k.type = CameraModelType::kKannalaBrandt;
  k.fx = 400, k.fy = 410, k.cx = 319.5, k.cy = 239.5;
  k.dist = {0.1, -0.01, 0.002, -0.0003, 0};
  k.width = 640, k.height = 480;
  const LiveCalibration c = scaled_calibration(k, live_image_size(640, 480));
  EXPECT_EQ(c.width, 320);
  EXPECT_DOUBLE_EQ(c.fx, 200);
  EXPECT_DOUBLE_EQ(c.fy, 205);
  EXPECT_DOUBLE_EQ(c.cx, 159.5) << "the centre pixel stays the centre";
  EXPECT_STREQ(c.distortion_model, "kannala_brandt");
  EXPECT_EQ(c.d_count, 4u);
  std::array<char, kCalibrationTextBytes> text{};
  const std::size_t n = format_camera_calibration(1'500'000'000, c, text.data(), text.size());
  ASSERT_GT(n, 0u);
  const std::string json(text.data(), n);
  EXPECT_NE(json.find(R"("timestamp":{"sec":1,"nsec":500000000})"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("D":[0.1,-0.01,0.002,-0.0003],"K":[200,0,159.5,0,205,119.5,0,0,1])"), std::string::npos)
      << json;
  EXPECT_EQ(json.back(), '}');
  EXPECT_EQ(format_camera_calibration(1'500'000'000, c, text.data(), n), 0u) << "one byte short: refused, not cut";
}

TEST(LiveFeatures, SplitsTracksByLandmarkAndScalesThem) {
  const std::array<TrackedFeature, 3> features = {{{10, 20, true}, {1.5, 3.5, false}, {30, 40, true}}};
  std::array<char, 2048> text{};
  const std::size_t n = format_image_annotations(0, features, 0.5, 0.5, text.data(), text.size());
  ASSERT_GT(n, 0u);
  const std::string json(text.data(), n);
  EXPECT_NE(json.find(R"("points":[{"x":4.75,"y":9.75},{"x":14.75,"y":19.75}]})"), std::string::npos) << json;
  EXPECT_NE(json.find(R"("points":[{"x":0.50,"y":1.50}]}]})"), std::string::npos) << json;
  EXPECT_EQ(format_image_annotations(0, features, 0.5, 0.5, text.data(), n), 0u);
}

TEST(LiveImage, RawImageCarriesThePixelsInBase64) {
  const std::vector<std::uint8_t> pixels = {'f', 'o', 'o', 'b', 'a', 'r'};
  std::array<char, 512> text{};
  const std::size_t n = format_raw_image(7, {3, 2}, pixels, text.data(), text.size());
  ASSERT_GT(n, 0u);
  EXPECT_EQ(std::string(text.data(), n),
            R"({"timestamp":{"sec":0,"nsec":7},"frame_id":"camera","width":3,"height":2,"encoding":"mono8",)"
            R"("step":3,"data":"Zm9vYmFy"})");
}

}  // namespace
}  // namespace uno::io
