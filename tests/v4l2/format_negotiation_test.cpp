#include "v4l2/format_negotiation.hpp"

#include <gtest/gtest.h>

namespace uno::platform {
namespace {

const OfferedFormat kYuyv{fourcc('Y', 'U', 'Y', 'V'), "YUYV 4:2:2"};
const OfferedFormat kMjpg{fourcc('M', 'J', 'P', 'G'), "Motion-JPEG"};
const OfferedFormat kGrey{fourcc('G', 'R', 'E', 'Y'), "8-bit Greyscale"};
const OfferedFormat kNv12{fourcc('N', 'V', '1', '2'), "Y/UV 4:2:0"};
const OfferedFormat kRgb3{fourcc('R', 'G', 'B', '3'), "24-bit RGB 8-8-8"};

TEST(PixelFormat, FourccRoundTripsAndParses) {
  EXPECT_EQ(fourcc_text(fourcc_of(CapturePixelFormat::kNv12)), "NV12");
  EXPECT_EQ(format_of_fourcc(fourcc('M', 'J', 'P', 'G')), CapturePixelFormat::kMjpeg);
  EXPECT_FALSE(format_of_fourcc(fourcc('R', 'G', 'B', '3')).has_value());
  EXPECT_EQ(parse_pixel_format("yuyv"), CapturePixelFormat::kYuyv);
  EXPECT_EQ(parse_pixel_format("MJPEG"), CapturePixelFormat::kMjpeg);
  EXPECT_EQ(parse_pixel_format("gray"), CapturePixelFormat::kGrey);
  EXPECT_FALSE(parse_pixel_format("RGB3").has_value());
  EXPECT_EQ(fourcc_text(fourcc('Y', '1', '6', ' ')), "Y16");
}

TEST(FormatNegotiation, PrefersTheCheapestConversionToGrey) {
  EXPECT_EQ(*choose_pixel_format({kMjpg, kYuyv, kGrey, kNv12}, std::nullopt, "/dev/video0"), CapturePixelFormat::kGrey);
  EXPECT_EQ(*choose_pixel_format({kMjpg, kYuyv, kNv12}, std::nullopt, "/dev/video0"), CapturePixelFormat::kNv12);
  EXPECT_EQ(*choose_pixel_format({kMjpg, kRgb3, kYuyv}, std::nullopt, "/dev/video0"), CapturePixelFormat::kYuyv);
  EXPECT_EQ(*choose_pixel_format({kRgb3, kMjpg}, std::nullopt, "/dev/video0"), CapturePixelFormat::kMjpeg);
}

TEST(FormatNegotiation, TakesARequestedFormatTheDeviceOffers) {
  EXPECT_EQ(*choose_pixel_format({kGrey, kMjpg}, CapturePixelFormat::kMjpeg, "/dev/video0"), CapturePixelFormat::kMjpeg);
}

TEST(FormatNegotiation, AnUnofferedRequestIsAUsageErrorListingTheOffer) {
  auto chosen = choose_pixel_format({kYuyv, kRgb3}, CapturePixelFormat::kNv12, "/dev/video2");
  ASSERT_FALSE(chosen.ok());
  EXPECT_EQ(chosen.error().code, ErrorCode::kUsage);
  EXPECT_EQ(chosen.error().message,
            "camera /dev/video2 does not offer the pixel format NV12; it offers: YUYV (YUYV 4:2:2), RGB3 (24-bit RGB 8-8-8)");
}

TEST(FormatNegotiation, NothingConvertibleIsAnInputErrorListingTheOffer) {
  auto chosen = choose_pixel_format({kRgb3}, std::nullopt, "/dev/video0");
  ASSERT_FALSE(chosen.ok());
  EXPECT_EQ(chosen.error().code, ErrorCode::kInput);
  EXPECT_NE(chosen.error().message.find("it offers: RGB3 (24-bit RGB 8-8-8)"), std::string::npos);
  auto none = choose_pixel_format({}, std::nullopt, "/dev/video0");
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("no capture format at all"), std::string::npos);
}

}  // namespace
}  // namespace uno::platform
