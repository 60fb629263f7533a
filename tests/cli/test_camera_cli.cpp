// The camera side of the CLI that needs no camera: what a user sees for a
// missing device, misplaced camera options, and `uno cameras` (the tests
// against a real driver run in the VM, tests/vm).
#include <string>

#include <gtest/gtest.h>

#include "cli_runner.hpp"

namespace {

using uno::test::run_uno;

TEST(CameraCli, AMissingCameraIsAnInputErrorNamingIt) {
  const auto result = run_uno("run /dev/video-uno-missing");
  EXPECT_EQ(result.exit_code, 3) << result.output;
  EXPECT_NE(result.output.find("/dev/video-uno-missing"), std::string::npos) << result.output;
  EXPECT_EQ(run_uno("record /dev/video-uno-missing out.unolog").exit_code, 3);
}

TEST(CameraCli, ACharacterDeviceThatIsNoCameraSaysSo) {
  const auto result = run_uno("run /dev/null");
  EXPECT_EQ(result.exit_code, 3) << result.output;
  EXPECT_NE(result.output.find("/dev/null is not a V4L2 device"), std::string::npos) << result.output;
}

TEST(CameraCli, CameraOptionsAreCheckedAndOnlyForCameras) {
  EXPECT_EQ(run_uno("run synthetic:car --size 640x480").exit_code, 2);
  EXPECT_EQ(run_uno("run /dev/video-uno-missing --size 640").exit_code, 2);
  EXPECT_EQ(run_uno("run /dev/video-uno-missing --pixel-format RGB3").exit_code, 2);
  EXPECT_EQ(run_uno("run /dev/video-uno-missing --fps 0").exit_code, 2);
}

TEST(CameraCli, CamerasListsOrSaysThereAreNone) {
  const auto result = run_uno("cameras");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_FALSE(result.output.empty());
  EXPECT_EQ(run_uno("cameras extra").exit_code, 2);
}

// The host has no camera: libcamera starts, finds none, and uno says so
// (exit 3 like a missing /dev/videoN), in a build with or without libcamera
// (without: a usage error naming the option to build it).
TEST(CameraCli, AMissingLibcameraCameraIsACleanError) {
#ifdef UNO_HAVE_LIBCAMERA
  constexpr int kExpected = 3;
  const char* expected_text = "no libcamera camera 'uno-missing'";
#else
  constexpr int kExpected = 2;
  const char* expected_text = "no libcamera support";
#endif
  const auto result = run_uno("run libcamera:uno-missing");
  EXPECT_EQ(result.exit_code, kExpected) << result.output;
  EXPECT_NE(result.output.find(expected_text), std::string::npos) << result.output;
  EXPECT_EQ(run_uno("record libcamera:7 out.unolog").exit_code, kExpected);
  // A spec with no camera in it is a usage error either way.
  EXPECT_EQ(run_uno("run libcamera:").exit_code, 2);
}

TEST(CameraCli, CamerasListsLibcameraAfterV4l2) {
  const auto result = run_uno("cameras");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("libcamera"), std::string::npos) << result.output;
}

}  // namespace
