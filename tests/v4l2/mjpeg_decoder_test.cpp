// The MJPEG path: a known image is encoded here with libjpeg-turbo, the way
// a webcam sends it (YCbCr, 4:2:2 chroma), then decoded by the adapter's
// decoder and compared with its luma.
#include "v4l2/mjpeg_decoder.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "v4l2/test_jpeg.hpp"

namespace uno::platform {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;

using test::encode_test_jpeg;

TEST(MjpegDecoder, DecodesTheLumaOfAColourJpeg) {
  const auto jpeg = encode_test_jpeg(kWidth, kHeight);
  MjpegDecoder decoder;
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  for (int repeat = 0; repeat < 2; ++repeat) {  // the decoder is reused frame after frame
    ASSERT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), kWidth, kHeight, grey.data()).ok());
    EXPECT_LE(test::worst_luma_error(grey.data(), kWidth, kWidth, kHeight), test::kJpegMaxLumaError);
  }
}

TEST(MjpegDecoder, AFrameOfAnotherSizeIsAnError) {
  const auto jpeg = encode_test_jpeg(kWidth, kHeight);
  MjpegDecoder decoder;
  std::vector<std::uint8_t> grey(2 * kWidth * kHeight);
  auto status = decoder.decode(jpeg.data(), jpeg.size(), 2 * kWidth, kHeight, grey.data());
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "MJPEG frame is 64x48, the negotiated size is 128x48");
  // And the decoder still works after it.
  EXPECT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), kWidth, kHeight, grey.data()).ok());
}

TEST(MjpegDecoder, ACorruptOrTruncatedFrameIsAnErrorNotACrash) {
  auto jpeg = encode_test_jpeg(kWidth, kHeight);
  MjpegDecoder decoder;
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  std::vector<std::uint8_t> garbage(100, 0x55);
  auto bad = decoder.decode(garbage.data(), garbage.size(), kWidth, kHeight, grey.data());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("MJPEG frame: "), std::string::npos);
  auto truncated = decoder.decode(jpeg.data(), jpeg.size() / 2, kWidth, kHeight, grey.data());
  EXPECT_FALSE(truncated.ok());
  EXPECT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), kWidth, kHeight, grey.data()).ok());
}

}  // namespace
}  // namespace uno::platform
