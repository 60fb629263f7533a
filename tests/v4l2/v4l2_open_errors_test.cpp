// What a user sees when the camera path is wrong, without a device.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "capture/default_camera.hpp"
#include "v4l2/v4l2_source.hpp"

namespace uno::platform {
namespace {

TEST(V4l2Open, AMissingDeviceIsAnInputErrorPointingToUnoCameras) {
  V4l2Request request;
  request.device = "/dev/video-uno-test-missing";
  auto source = V4l2Source::open(request);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kInput);
  EXPECT_EQ(source.error().message,
            "no camera at /dev/video-uno-test-missing (No such file or directory); `uno cameras` lists the attached ones");
}

TEST(V4l2Open, AFileThatIsNotADeviceSaysSo) {
  const auto path = std::filesystem::temp_directory_path() / "uno_v4l2_not_a_device";
  std::ofstream(path) << "not a camera";
  V4l2Request request;
  request.device = path.string();
  auto source = V4l2Source::open(request);
  std::filesystem::remove(path);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kInput);
  EXPECT_NE(source.error().message.find("is not a V4L2 device"), std::string::npos) << source.error().message;
}

TEST(DefaultCamera, IsACentredPinholeWithTheWidthAsFocalLength) {
  auto camera = default_camera_guess(640, 480);
  ASSERT_TRUE(camera.ok());
  EXPECT_EQ(camera->type(), CameraModelType::kPinhole);
  EXPECT_EQ(camera->intrinsics().fx, 640);
  EXPECT_EQ(camera->intrinsics().fy, 640);
  EXPECT_EQ(camera->intrinsics().cx, 320);
  EXPECT_EQ(camera->intrinsics().cy, 240);
  EXPECT_NE(default_camera_warning("/dev/video0").find("--calib"), std::string::npos);
}

}  // namespace
}  // namespace uno::platform
