#include "libcamera/luma_format.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace uno::platform {
namespace {

const std::string kCamera = "libcamera:0";

TEST(LumaFormat, TheFewestBytesPerPixelWin) {
  auto chosen = choose_luma_format({"BGR888", "YUYV", "NV12", "R8"}, "", kCamera);
  ASSERT_TRUE(chosen) << chosen.error().message;
  EXPECT_EQ(chosen->name, "R8");
  EXPECT_EQ(chosen->layout, LumaLayout::kGrey);
  chosen = choose_luma_format({"BGR888", "YUYV", "NV12"}, "", kCamera);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->name, "NV12");
  EXPECT_EQ(chosen->layout, LumaLayout::kYPlane);
  chosen = choose_luma_format({"UYVY", "BGR888", "YUYV"}, "", kCamera);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->name, "YUYV");
}

TEST(LumaFormat, RgbOnlyIsComputedGreyInTheRightByteOrder) {
  // vimc's scaler: libcamera's RGB888 is DRM's, bytes B, G, R in memory.
  auto chosen = choose_luma_format({"RGB888", "BGR888"}, "", kCamera);
  ASSERT_TRUE(chosen);
  EXPECT_TRUE(chosen->computed);
  EXPECT_EQ(chosen->name, "BGR888");
  EXPECT_EQ(chosen->layout, LumaLayout::kBytesRgb);
  ASSERT_TRUE(luma_format("RGB888"));
  EXPECT_EQ(luma_format("RGB888")->layout, LumaLayout::kBytesBgr);
  EXPECT_FALSE(luma_format("NV12")->computed);
}

TEST(LumaFormat, ARequestedFormatMustBeOfferedAndConvertible) {
  auto chosen = choose_luma_format({"BGR888", "NV12"}, "bgr888", kCamera);
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen->name, "BGR888");
  chosen = choose_luma_format({"BGR888", "NV12"}, "R8", kCamera);
  ASSERT_FALSE(chosen);
  EXPECT_EQ(chosen.error().code, ErrorCode::kUsage);
  EXPECT_NE(chosen.error().message.find("offered: BGR888, NV12"), std::string::npos) << chosen.error().message;
  chosen = choose_luma_format({"MJPEG"}, "MJPEG", kCamera);
  ASSERT_FALSE(chosen);
  EXPECT_EQ(chosen.error().code, ErrorCode::kUsage);
}

TEST(LumaFormat, NoneConvertibleIsAnInputErrorListingTheOffer) {
  auto chosen = choose_luma_format({"SBGGR10", "MJPEG"}, "", kCamera);
  ASSERT_FALSE(chosen);
  EXPECT_EQ(chosen.error().code, ErrorCode::kInput);
  EXPECT_NE(chosen.error().message.find("libcamera:0"), std::string::npos);
  EXPECT_NE(chosen.error().message.find("offered: SBGGR10, MJPEG"), std::string::npos) << chosen.error().message;
}

}  // namespace
}  // namespace uno::platform
