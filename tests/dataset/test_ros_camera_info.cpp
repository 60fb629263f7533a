// sensor_msgs/CameraInfo bytes (laid out here by hand, as ROS 1
// serialises them) to intrinsics: K and the size, each distortion model
// uno has, and a message cut short, a skewed K or an unknown model refused
// with an error, never read past its end.
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dataset/ros_camera_info.hpp"

namespace uno::dataset {
namespace {

void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_f64(std::vector<std::uint8_t>& out, double v) {
  std::uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof bits);
  for (int i = 0; i < 8; ++i) out.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
}
void put_text(std::vector<std::uint8_t>& out, const std::string& s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  out.insert(out.end(), s.begin(), s.end());
}

// Header, size, model, D, K, R, P, binning, ROI: the whole message.
std::vector<std::uint8_t> camera_info(const std::string& model, const std::vector<double>& d, double skew = 0) {
  std::vector<std::uint8_t> m;
  put_u32(m, 7);  // seq
  put_u32(m, 12);
  put_u32(m, 500);  // stamp
  put_text(m, "cam0");
  put_u32(m, 480);  // height
  put_u32(m, 752);  // width
  put_text(m, model);
  put_u32(m, static_cast<std::uint32_t>(d.size()));
  for (const double v : d) put_f64(m, v);
  for (const double v : {458.654, skew, 367.215, 0.0, 457.296, 248.375, 0.0, 0.0, 1.0}) put_f64(m, v);
  for (int i = 0; i < 9 + 12; ++i) put_f64(m, 0.0);  // R, P: not used
  for (int i = 0; i < 6; ++i) put_u32(m, 0);         // binning, ROI offsets and size
  m.push_back(0);                                    // do_rectify
  return m;
}

TEST(RosCameraInfo, PlumbBobGivesKAndTheDistortion) {
  const auto k = decode_ros_camera_info(camera_info("plumb_bob", {-0.28, 0.07, 0.0002, 1.8e-05, 0}), "bag");
  ASSERT_TRUE(k.ok()) << k.error().message;
  EXPECT_EQ(k->width, 752);
  EXPECT_EQ(k->height, 480);
  EXPECT_EQ(k->fx, 458.654);
  EXPECT_EQ(k->fy, 457.296);
  EXPECT_EQ(k->cx, 367.215);
  EXPECT_EQ(k->cy, 248.375);
  EXPECT_EQ(k->type, CameraModelType::kRadTan);
  EXPECT_EQ(k->dist[0], -0.28);
  EXPECT_EQ(k->dist[3], 1.8e-05);
}

TEST(RosCameraInfo, ZeroOrNoDistortionIsAPinholeAndEquidistantIsKannalaBrandt) {
  EXPECT_EQ(decode_ros_camera_info(camera_info("plumb_bob", {0, 0, 0, 0, 0}), "bag")->type, CameraModelType::kPinhole);
  EXPECT_EQ(decode_ros_camera_info(camera_info("", {}), "bag")->type, CameraModelType::kPinhole);
  const auto fisheye = decode_ros_camera_info(camera_info("equidistant", {0.01, -0.002, 0.0007, -0.0001}), "bag");
  ASSERT_TRUE(fisheye.ok()) << fisheye.error().message;
  EXPECT_EQ(fisheye->type, CameraModelType::kKannalaBrandt);
  EXPECT_EQ(fisheye->dist[2], 0.0007);
}

TEST(RosCameraInfo, RefusesWhatItCannotUse) {
  EXPECT_FALSE(decode_ros_camera_info(camera_info("plumb_bob", {0, 0, 0, 0, 0}, 0.5), "bag").ok()) << "skew";
  const auto unknown = decode_ros_camera_info(camera_info("fov", {0.9}), "bag: topic /cam0/camera_info");
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().code, ErrorCode::kInput);
  EXPECT_NE(unknown.error().message.find("/cam0/camera_info"), std::string::npos) << unknown.error().message;
  EXPECT_FALSE(decode_ros_camera_info(camera_info("plumb_bob", {0.1, 0.2, 0.3}), "bag").ok()) << "3 coefficients";
  // Cut anywhere before the end of K: an error, never a read past the end.
  const std::vector<std::uint8_t> whole = camera_info("plumb_bob", {-0.28, 0.07, 0.0002, 1.8e-05, 0});
  const std::size_t end_of_k = whole.size() - (9 + 12) * 8 - 6 * 4 - 1;
  for (std::size_t n = 0; n < end_of_k; ++n) {
    const std::vector<std::uint8_t> cut(whole.begin(), whole.begin() + static_cast<std::ptrdiff_t>(n));
    EXPECT_FALSE(decode_ros_camera_info(cut, "bag").ok()) << "cut at " << n;
  }
  EXPECT_TRUE(decode_ros_camera_info(std::vector<std::uint8_t>(whole.begin(), whole.begin() + end_of_k), "bag").ok());
}

}  // namespace
}  // namespace uno::dataset
