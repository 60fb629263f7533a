// The V4L2 adapter against a real kernel driver (vivid), inside the VM that
// tests/vm/run_vm_tests.sh boots. Not run on the host (no vivid there): the
// VM script runs this binary; ctest runs the script (label vm).
//
// The tests run in file order and the disconnect test comes last: after
// it, vivid's device stays gone until every handle on it is closed. The
// faults (vivid's error-injection controls, vivid_faults.hpp) come before it.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/cli_runner.hpp"
#include "support/allocation_counter.hpp"
#include "v4l2/test_jpeg.hpp"
#include "v4l2/v4l2_source.hpp"
#include "vm/early_end_checks.hpp"
#include "vm/live_stream_checks.hpp"
#include "vm/loopback_producer.hpp"
#include "vm/vivid_device.hpp"
#include "vm/vivid_faults.hpp"

namespace uno::platform {
namespace {

constexpr int kWidth = 320;  // a vivid webcam size; small, for TCG's ~5 fps
constexpr int kHeight = 180;
constexpr int kFrames = 5;
// --max-frames for the fault tests' runs, which a fault ends long before.
constexpr int kUnboundedFrames = 100000;

class VividTest : public ::testing::Test {
 protected:
  void SetUp() override {
    device_ = test::find_vivid_capture();
    if (device_.empty()) GTEST_SKIP() << "no vivid capture device (run inside tests/vm/run_vm_tests.sh)";
  }
  V4l2Request request(std::optional<CapturePixelFormat> format) const {
    V4l2Request r;
    r.device = device_;
    r.format = format;
    r.size = ImageSize{kWidth, kHeight};
    return r;
  }
  // A camera run (camera_run) into `trajectory`, made anew, while `faults`
  // hit the camera (run_uno_with_vivid_faults says when).
  test::FaultedRun run_with_faults(const std::string& trajectory, const std::vector<test::VividFault>& faults,
                                   std::size_t poses_before_fault, int max_frames = kUnboundedFrames) const;
  std::string device_;
};

TEST_F(VividTest, GreyYuyvAndNv12EachNegotiateAndStream) {
  for (CapturePixelFormat format : {CapturePixelFormat::kGrey, CapturePixelFormat::kYuyv, CapturePixelFormat::kNv12}) {
    SCOPED_TRACE(to_string(format));
    auto source = V4l2Source::open(request(format));
    ASSERT_TRUE(source.ok()) << source.error().message;
    EXPECT_EQ((*source)->format().format, format);
    EXPECT_EQ((*source)->format().width, kWidth);
    EXPECT_EQ((*source)->format().height, kHeight);
    EXPECT_EQ((*source)->mode(), SourceMode::kLive);
    test::expect_streams(**source, kFrames, kWidth, kHeight);
  }
}

TEST_F(VividTest, PreferredFormatIsGreyWithoutARequest) {
  auto source = V4l2Source::open(request(std::nullopt));
  ASSERT_TRUE(source.ok()) << source.error().message;
  EXPECT_EQ((*source)->format().format, CapturePixelFormat::kGrey);
}

TEST_F(VividTest, ConversionMakesNoHeapAllocationPerFrame) {
  auto source = V4l2Source::open(request(CapturePixelFormat::kYuyv));
  ASSERT_TRUE(source.ok()) << source.error().message;
  ASSERT_TRUE((*source)->next().ok());  // warm-up
  const std::size_t before = test::allocation_count();
  for (int i = 0; i < kFrames; ++i) ASSERT_TRUE((*source)->next().ok());
  EXPECT_EQ(test::allocation_count(), before);
}

TEST_F(VividTest, UnsupportedFormatListsWhatTheDeviceOffers) {
  auto source = V4l2Source::open(request(CapturePixelFormat::kMjpeg));
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kUsage);
  const std::string& message = source.error().message;
  EXPECT_NE(message.find("does not offer the pixel format MJPG; it offers: "), std::string::npos) << message;
  for (const char* offered : {"YUYV", "GREY", "NV12"}) EXPECT_NE(message.find(offered), std::string::npos) << message;
}

TEST_F(VividTest, UnofferedSizeIsAUsageError) {
  V4l2Request r = request(CapturePixelFormat::kYuyv);
  r.size = ImageSize{333, 222};
  auto source = V4l2Source::open(r);
  ASSERT_FALSE(source.ok());
  EXPECT_EQ(source.error().code, ErrorCode::kUsage);
  EXPECT_NE(source.error().message.find("does not offer 333x222"), std::string::npos) << source.error().message;
}

TEST_F(VividTest, ABusyDeviceSaysSo) {
  auto first = V4l2Source::open(request(CapturePixelFormat::kYuyv));
  ASSERT_TRUE(first.ok()) << first.error().message;
  auto second = V4l2Source::open(request(CapturePixelFormat::kYuyv));
  ASSERT_FALSE(second.ok());
  EXPECT_EQ(second.error().code, ErrorCode::kRuntime);
  EXPECT_NE(second.error().message.find("is busy"), std::string::npos) << second.error().message;
}

TEST_F(VividTest, UnoCamerasListsVividWithItsFormats) {
  const auto result = test::run_uno("cameras");
  EXPECT_EQ(result.exit_code, 0) << result.output;
  EXPECT_NE(result.output.find(device_ + "  vivid"), std::string::npos) << result.output;
  for (const char* format : {"* GREY", "* YUYV", "* NV12"}) EXPECT_NE(result.output.find(format), std::string::npos) << result.output;
}

TEST_F(VividTest, RecordThenReplay) {
  const std::string log = "/tmp/uno_vm_vivid.unolog";
  const auto recorded = test::run_uno("record " + device_ + " " + log + " --max-frames 10 --size 320x180 --quiet");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  EXPECT_NE(recorded.output.find("recorded 10 frames (320x180"), std::string::npos) << recorded.output;
  EXPECT_NE(recorded.output.find("warning: no --calib for " + device_), std::string::npos) << recorded.output;
  const auto replayed = test::run_uno("run " + log + " --quiet");
  EXPECT_EQ(replayed.exit_code, 0) << replayed.output;
  EXPECT_NE(replayed.output.find("frames 10 "), std::string::npos) << replayed.output;
}

// MJPEG through v4l2loopback: this test writes JPEG frames into the
// loopback's output side, the adapter captures and decodes them.
TEST(LoopbackTest, MjpegFramesAreDecodedToTheirLumaThenAStallTimesOut) {
  const std::string device = test::find_loopback();
  if (device.empty()) GTEST_SKIP() << "no v4l2loopback device (tests/vm/build_v4l2loopback.sh)";
  constexpr int kJpegWidth = 320;
  constexpr int kJpegHeight = 240;
  const std::vector<std::uint8_t> jpeg = test::encode_test_jpeg(kJpegWidth, kJpegHeight);
  test::LoopbackProducer producer;
  using test::LoopbackProducer;
  ASSERT_EQ(producer.start(device, fourcc_of(CapturePixelFormat::kMjpeg), kJpegWidth, kJpegHeight, jpeg), "");
  V4l2Request r;
  r.device = device;
  r.format = CapturePixelFormat::kMjpeg;
  r.size = ImageSize{kJpegWidth, kJpegHeight};
  auto source = V4l2Source::open(r);
  ASSERT_TRUE(source.ok()) << source.error().message;
  TimeNs previous_ns = 0;
  for (int i = 0; i < kFrames; ++i) {
    auto frame = (*source)->next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->has_value());
    const ImageView& image = (**frame).image;
    ASSERT_EQ(image.width, kJpegWidth);
    ASSERT_EQ(image.height, kJpegHeight);
    EXPECT_LE(test::worst_luma_error(image.data, image.stride_bytes, kJpegWidth, kJpegHeight), test::kJpegMaxLumaError);
    EXPECT_GT((**frame).t_ns, previous_ns);
    previous_ns = (**frame).t_ns;
  }
  // A camera that stops sending: the poll timeout, an error (exit 4).
  producer.pause();
  Result<std::optional<Frame>> stalled = std::optional<Frame>();
  for (int i = 0; i < LoopbackProducer::kMaxBuffered && stalled.ok(); ++i) stalled = (*source)->next();
  ASSERT_FALSE(stalled.ok());
  EXPECT_EQ(stalled.error().code, ErrorCode::kRuntime);
  EXPECT_NE(stalled.error().message.find("delivered no frame within 5000 ms (poll timeout)"), std::string::npos)
      << stalled.error().message;
}

// Ctrl-C ends a camera run cleanly: exit 0, the summary, every pose written.
TEST_F(VividTest, InterruptEndsTheRunCleanly) {
  const std::string trajectory = "/tmp/uno_vm_interrupt.txt";
  std::filesystem::remove(trajectory);
  const auto result = test::run_uno_interrupted(8, "run " + device_ + " --size 320x180 --threads 3 --out " + trajectory);
  EXPECT_EQ(result.exit_code, 0) << result.output;
  test::expect_every_pose_written(result, trajectory, "interrupted run");
}

// ---- faults at the camera (platform/v4l2/README.md says what each does) ----

// A camera run with output, for the fault tests.
std::string camera_run(const std::string& device, const std::string& trajectory, int max_frames = kUnboundedFrames) {
  return "run " + device + " --size 320x180 --threads 2 --max-frames " + std::to_string(max_frames) + " --out " +
         trajectory;
}

test::FaultedRun VividTest::run_with_faults(const std::string& trajectory, const std::vector<test::VividFault>& faults,
                                            std::size_t poses_before_fault, int max_frames) const {
  std::filesystem::remove(trajectory);
  return test::run_uno_with_vivid_faults(device_, camera_run(device_, trajectory, max_frames), trajectory, faults,
                                         poses_before_fault);
}

// What a run that met a fault mid-stream must leave: the summary, and every
// pose it computed in the trajectory file, one TUM line per frame with a pose.
void expect_run_kept_its_poses(const test::FaultedRun& run, const std::string& trajectory, const char* label) {
  EXPECT_EQ(run.fault_error, "");
  ASSERT_TRUE(std::filesystem::exists(trajectory)) << "the trajectory file is kept";
  test::expect_every_pose_written(run.result, trajectory, label);
  const std::string text = test::read_file(trajectory);
  EXPECT_GT(test::line_count(text), 0U);
  EXPECT_EQ(test::check_tum_lines(text), "");
}

// A fault that ends the run: exit 4, "camera DEVICE <what>", the poses kept.
void expect_ended_by_fault(const test::FaultedRun& run, const std::string& device, const std::string& what,
                           const std::string& trajectory, const char* label) {
  EXPECT_EQ(run.result.exit_code, 4) << run.result.output;
  EXPECT_NE(run.result.output.find("camera " + device + " " + what), std::string::npos) << run.result.output;
  expect_run_kept_its_poses(run, trajectory, label);
}

// The unplug test waits for these in the file first: poses already written
// survive the fault (the other faults hit before VO wrote any, 10 s in).
constexpr std::size_t kPosesBeforeUnplug = 5;

// A run that cannot start leaves an existing output file as it was.
constexpr const char* kEarlierOutput = "0.0 0 0 0 0 0 0 1\n";

TEST_F(VividTest, AFrameTheDriverFlagsCorruptIsSkippedAndCounted) {
  auto source = V4l2Source::open(request(CapturePixelFormat::kYuyv));
  ASSERT_TRUE(source.ok()) << source.error().message;
  for (int i = 0; i < 2; ++i) ASSERT_TRUE((*source)->next().ok());
  // Right after a frame was queued again, so vivid has a buffer to flag.
  ASSERT_EQ(test::set_vivid_control(device_, "Inject V4L2_BUF_FLAG_ERROR", 1), "");
  // The flagged buffer is among the next kMmapBuffers + 1 the driver fills.
  for (int i = 2; i < 2 + kMmapBuffers + 2; ++i) {
    auto frame = (*source)->next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->has_value());
    EXPECT_EQ((**frame).index, static_cast<std::uint64_t>(i)) << "delivered frames are numbered without gaps";
  }
  EXPECT_EQ((*source)->frames_skipped(), 1U);
}

// Transient faults: frames flagged corrupt are skipped and counted, a
// buffer the driver refuses once is queued again; the run goes on.
TEST_F(VividTest, TransientFaultsAreSkippedAndTheRunGoesOn) {
  const std::string trajectory = "/tmp/uno_vm_transient.txt";
  const std::vector<test::VividFault> faults = {{"Inject V4L2_BUF_FLAG_ERROR"},
                                                {"Inject VIDIOC_QBUF Error"},
                                                {"Inject V4L2_BUF_FLAG_ERROR"}};
  const auto run = run_with_faults(trajectory, faults, 0, 30);
  EXPECT_EQ(run.result.exit_code, 0) << run.result.output;
  EXPECT_NE(run.result.output.find("frames 30 "), std::string::npos) << run.result.output;
  // Two presses, two flagged frames; vivid drops a press that finds no
  // queued buffer, hence "at least one".
  const auto at = run.result.output.find("source: skipped ");
  unsigned skipped = 0;
  ASSERT_NE(at, std::string::npos) << run.result.output;
  ASSERT_EQ(std::sscanf(run.result.output.c_str() + at, "source: skipped %u corrupt frame", &skipped), 1);
  EXPECT_GE(skipped, 1U);
  EXPECT_LE(skipped, 2U);
  std::printf("transient faults run: %u corrupt frames skipped\n", skipped);
  expect_run_kept_its_poses(run, trajectory, "transient faults run");
}

// A stalled stream (vivid drops every buffer): the poll timeout ends the
// run with exit 4 after kFrameTimeoutMs.
TEST_F(VividTest, AStalledStreamTimesOutWithExit4AndKeepsTheTrajectory) {
  const std::string trajectory = "/tmp/uno_vm_stall.txt";
  const auto run = run_with_faults(trajectory, {{"Percentage of Dropped Buffers", 100}}, 0);
  EXPECT_EQ(test::set_vivid_control(device_, "Percentage of Dropped Buffers", 0), "");
  expect_ended_by_fault(run, device_, "delivered no frame within 5000 ms (poll timeout)", trajectory, "stalled run");
}

// vb2_queue_error: the queue is dead until streaming stops; uno stops.
TEST_F(VividTest, AFatalStreamingErrorEndsTheRunWithExit4AndKeepsTheTrajectory) {
  const std::string trajectory = "/tmp/uno_vm_fatal.txt";
  const auto run = run_with_faults(trajectory, {{"Inject Fatal Streaming Error"}}, 0);
  expect_ended_by_fault(run, device_, "stopped streaming: the driver reported a fatal error", trajectory,
                        "fatal error run");
}

// vivid refuses the next VIDIOC_REQBUFS: asked again, it grants them.
TEST_F(VividTest, ABufferRequestRefusedOnceIsMadeAgain) {
  ASSERT_EQ(test::set_vivid_control(device_, "Inject VIDIOC_REQBUFS Error", 1), "");
  auto source = V4l2Source::open(request(CapturePixelFormat::kYuyv));
  ASSERT_TRUE(source.ok()) << source.error().message;
  auto frame = (*source)->next();
  ASSERT_TRUE(frame.ok()) << frame.error().message;
  EXPECT_TRUE(frame->has_value());
}

TEST_F(VividTest, AFailedStreamStartIsExit4AndLeavesTheOutputAlone) {
  const std::string trajectory = "/tmp/uno_vm_streamon.txt";
  test::write_file(trajectory, kEarlierOutput);
  ASSERT_EQ(test::set_vivid_control(device_, "Inject VIDIOC_STREAMON Error", 1), "");
  const auto result = test::run_uno(camera_run(device_, trajectory));
  EXPECT_EQ(result.exit_code, 4) << result.output;
  EXPECT_NE(result.output.find("camera " + device_ + " could not start streaming (VIDIOC_STREAMON: "),
            std::string::npos)
      << result.output;
  EXPECT_EQ(test::read_file(trajectory), kEarlierOutput);
}

// Another process streams from the camera: uno's open is refused.
TEST_F(VividTest, ACameraInUseByAnotherProcessIsExit4NamingIt) {
  auto holder = V4l2Source::open(request(CapturePixelFormat::kYuyv));
  ASSERT_TRUE(holder.ok()) << holder.error().message;
  const std::string trajectory = "/tmp/uno_vm_busy.txt";
  test::write_file(trajectory, kEarlierOutput);
  const auto result = test::run_uno(camera_run(device_, trajectory));
  EXPECT_EQ(result.exit_code, 4) << result.output;
  EXPECT_NE(result.output.find("uno run: camera " + device_ + " is busy ("), std::string::npos) << result.output;
  EXPECT_EQ(test::read_file(trajectory), kEarlierOutput);
}

// Last: vivid's node is gone after this until every handle on it is closed.
TEST_F(VividTest, ZzUnpluggedMidStreamEndsTheRunWithExit4AndKeepsTheTrajectory) {
  const std::string trajectory = "/tmp/uno_vm_unplug.txt";
  const auto run = run_with_faults(trajectory, {{"Disconnect"}}, kPosesBeforeUnplug);
  EXPECT_GE(test::line_count(test::read_file(trajectory)), kPosesBeforeUnplug);
  expect_ended_by_fault(run, device_, "was lost mid-stream", trajectory, "unplug run");
}

}  // namespace
}  // namespace uno::platform
