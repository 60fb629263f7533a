// The libcamera adapter against a real pipeline (vimc: sensor -> debayer ->
// scaler -> capture, driven by libcamera's vimc pipeline handler and its
// IPA from libcamera-ipa), inside the VM that tests/vm/run_vm_tests.sh
// boots, after test_v4l2_vm in the same boot. Not run on the host (no vimc
// there): the VM script runs this binary; ctest runs the script (label vm).
#include <cstdio>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_runner.hpp"
#include "libcamera/libcamera_camera_list.hpp"
#include "libcamera/libcamera_source.hpp"
#include "support/allocation_counter.hpp"
#include "vm/early_end_checks.hpp"
#include "vm/live_stream_checks.hpp"

namespace uno::platform {
namespace {

constexpr const char* kVimcId = "platform/vimc.0 Sensor B";
constexpr int kFrames = 5;
// Where Debian's libcamera-ipa puts the vimc IPA (the host root, read-only).
constexpr const char* kVimcIpa = "/usr/lib/x86_64-linux-gnu/libcamera/ipa_vimc.so";

class VimcTest : public ::testing::Test {
 protected:
  void SetUp() override {
    bool found = false;
    for (const auto& camera : list_libcamera_cameras()) found = found || camera.id == kVimcId;
    if (!found) GTEST_SKIP() << "libcamera sees no vimc camera (run inside tests/vm/run_vm_tests.sh)";
  }
  static LibcameraRequest request(const std::string& camera) {
    LibcameraRequest r;
    r.camera = camera;
    return r;
  }
};

void expect_streams(LibcameraSource& source) {
  test::expect_streams(source, kFrames, source.format().width, source.format().height);
}

TEST_F(VimcTest, TheIpaModulesOfLibcameraIpaAreThere) {
  EXPECT_TRUE(std::filesystem::exists(kVimcIpa)) << kVimcIpa;
}

TEST_F(VimcTest, UnoCamerasListsVimcWithItsFormats) {
  const auto result = test::run_uno("cameras");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find(std::string("libcamera:0  ") + kVimcId), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("* BGR888"), std::string::npos) << result.output;
  std::printf("%s", result.output.c_str());
}

TEST_F(VimcTest, OpensByIndexAndStreamsGreyComputedFromRgb) {
  auto source = LibcameraSource::open(request("0"));
  ASSERT_TRUE(source.ok()) << source.error().message;
  const LibcameraFormat& format = (*source)->format();
  EXPECT_EQ(format.camera_id, kVimcId);
  EXPECT_EQ(format.pixel_format, "BGR888");  // vimc's scaler offers RGB only: the first RGB layout
  EXPECT_TRUE(format.computed_grey);
  EXPECT_EQ((*source)->mode(), SourceMode::kLive);
  std::printf("opened: %s\n", (*source)->describe().c_str());
  expect_streams(**source);
}

TEST_F(VimcTest, OpensById) {
  auto source = LibcameraSource::open(request(kVimcId));
  ASSERT_TRUE(source.ok()) << source.error().message;
  expect_streams(**source);
}

// What a frame costs in heap allocations: uno's part is none (the grey
// image and the requests are made at open); libcamera's own (its message
// per queued request, on its thread too) is counted here and printed.
TEST_F(VimcTest, AllocationsPerFrameAreMeasured) {
  auto source = LibcameraSource::open(request("0"));
  ASSERT_TRUE(source.ok()) << source.error().message;
  ASSERT_TRUE((*source)->next().ok());  // warm-up
  const std::size_t before = test::allocation_count();
  for (int i = 0; i < kFrames; ++i) ASSERT_TRUE((*source)->next().ok());
  const double per_frame = static_cast<double>(test::allocation_count() - before) / kFrames;
  std::printf("libcamera: %.1f heap allocations per frame (whole process, libcamera's threads included)\n", per_frame);
}

TEST_F(VimcTest, AnUnofferedFormatOrSizeListsTheOffer) {
  LibcameraRequest r = request("0");
  r.pixel_format = "R8";
  auto source = LibcameraSource::open(r);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kUsage);
  EXPECT_NE(source.error().message.find("offered: "), std::string::npos) << source.error().message;
  EXPECT_NE(source.error().message.find("BGR888"), std::string::npos) << source.error().message;
  r = request("0");
  r.size = ImageSize{5000, 5000};
  source = LibcameraSource::open(r);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kUsage);
  EXPECT_NE(source.error().message.find("does not offer 5000x5000"), std::string::npos) << source.error().message;
}

TEST_F(VimcTest, NoSuchCameraListsThePresentOnes) {
  auto source = LibcameraSource::open(request("7"));
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kInput);
  EXPECT_NE(source.error().message.find(std::string("libcamera:0 = '") + kVimcId + "'"), std::string::npos)
      << source.error().message;
}

TEST_F(VimcTest, ABusyCameraSaysSoInProcessAndToUnoRun) {
  auto first = LibcameraSource::open(request("0"));
  ASSERT_TRUE(first.ok()) << first.error().message;
  auto second = LibcameraSource::open(request("0"));
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error().code, ErrorCode::kRuntime);
  EXPECT_NE(second.error().message.find("is busy"), std::string::npos) << second.error().message;
  const auto other = test::run_uno("run libcamera:0 --max-frames 5 --quiet");
  EXPECT_EQ(other.exit_code, 4) << other.output;
  EXPECT_NE(other.output.find("is busy"), std::string::npos) << other.output;
}

TEST_F(VimcTest, UnoRunTracksFiveFrames) {
  const std::string trajectory = "/tmp/uno_vm_libcamera.txt";
  const auto result = test::run_uno("run libcamera:0 --max-frames 5 --out " + trajectory);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find("frames 5 "), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("uno computes grey from BGR888"), std::string::npos) << result.output;
  EXPECT_NE(result.output.find("no --calib for libcamera:0"), std::string::npos) << result.output;
  EXPECT_TRUE(std::filesystem::exists(trajectory));
}

TEST_F(VimcTest, RecordThenReplay) {
  const std::string log = "/tmp/uno_vm_vimc.unolog";
  const auto recorded = test::run_uno("record libcamera:0 " + log + " --max-frames 5 --quiet");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  EXPECT_NE(recorded.output.find("recorded 5 frames"), std::string::npos) << recorded.output;
  const auto replayed = test::run_uno("run " + log + " --quiet");
  EXPECT_EQ(replayed.exit_code, 0) << replayed.output;
  EXPECT_NE(replayed.output.find("frames 5 "), std::string::npos) << replayed.output;
}

// Ctrl-C ends a libcamera run cleanly too: the stop signals are blocked
// before libcamera starts its threads, so none of them takes the signal.
TEST_F(VimcTest, InterruptEndsTheRunCleanly) {
  const std::string trajectory = "/tmp/uno_vm_libcamera_interrupt.txt";
  std::filesystem::remove(trajectory);
  const auto result = test::run_uno_interrupted(5, "run libcamera:0 --threads 3 --out " + trajectory);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  test::expect_every_pose_written(result, trajectory, "interrupted libcamera run");
}

}  // namespace
}  // namespace uno::platform
