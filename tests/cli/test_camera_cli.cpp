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

}  // namespace
