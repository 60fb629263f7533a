// `uno run FILE.bag` on bags written by Debian's python3-rosbag (the
// reference writer; write_rosbag.py) from the shared sequences: every
// image encoding and CompressedImage (PNG, JPEG) gives the trajectory of
// the folder replay bit for bit. Compressed chunks, a bag cut short, a
// damaged chunk, a missing topic, two image topics and no calibration
// (neither --calib nor a CameraInfo topic) each fail with the exit code and
// message that say what to do; a CameraInfo topic stands in for --calib. Skips, saying
// so, where python3-rosbag or the shared data is not installed.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_runner.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

constexpr int kFrames = 10;

std::string writer_missing() {
  if (run_shell("/usr/bin/python3 -c 'import rosbag, sensor_msgs.msg'").exit_code != 0) {
    return "python3-rosbag and python3-sensor-msgs are not installed (.ci/setup installs them)";
  }
  return "";
}

CommandResult write_bag(const std::filesystem::path& folder, const std::filesystem::path& bag,
                        const std::string& args) {
  return run_shell(std::string("/usr/bin/python3 ") + UNO_ROSBAG_WRITER + " " + folder.string() + " " + bag.string() +
                   " " + args);
}

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The folder's trajectory and the bag's, for kFrames frames.
void expect_same_trajectory(const std::filesystem::path& folder, const std::string& mode, const ScratchDir& dir) {
  const auto bag = dir / (mode + ".bag");
  const CommandResult written = write_bag(folder, bag, mode + " --frames " + std::to_string(kFrames));
  ASSERT_EQ(written.exit_code, 0) << written.output;
  const std::string quiet = " --quiet --max-frames " + std::to_string(kFrames) + " --out ";
  const CommandResult from_folder = run_uno("run " + folder.string() + quiet + (dir / "folder.txt").string());
  ASSERT_EQ(from_folder.exit_code, 0) << from_folder.output;
  const auto start = std::chrono::steady_clock::now();
  const CommandResult from_bag = run_uno("run " + bag.string() + " --calib " + (folder / "calib.txt").string() + quiet +
                                         (dir / (mode + ".txt")).string());
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  ASSERT_EQ(from_bag.exit_code, 0) << from_bag.output;
  const std::string expected = read_text(dir / "folder.txt");
  EXPECT_FALSE(expected.empty());
  EXPECT_EQ(read_text(dir / (mode + ".txt")), expected) << mode << ": the bag's trajectory differs from the folder's";
  std::printf("%s: %d frames, %.1f MB bag, run %.2f s\n", mode.c_str(), kFrames,
              static_cast<double>(std::filesystem::file_size(bag)) / 1e6, seconds);
}

TEST(RosbagCli, EveryEncodingReplaysAsTheFolder) {
  if (const std::string why = writer_missing(); !why.empty()) GTEST_SKIP() << why;
  UNO_REQUIRE_SEQUENCE(kitti, "kitti06_0000_0050");
  ScratchDir dir("rosbag_encodings");
  for (const char* mode : {"mono8", "rgb8", "bgr8", "compressed"}) expect_same_trajectory(kitti, mode, dir);
}

TEST(RosbagCli, CompressedJpegReplaysAsTheFolder) {
  if (const std::string why = writer_missing(); !why.empty()) GTEST_SKIP() << why;
  UNO_REQUIRE_SEQUENCE(tsukuba, "tsukuba_matlab150");
  ScratchDir dir("rosbag_jpeg");
  expect_same_trajectory(tsukuba, "compressed", dir);
}

// Without --calib the bag's sensor_msgs/CameraInfo (written from the
// folder's calib.txt) is the calibration: the same trajectory, bit for bit.
TEST(RosbagCli, CameraInfoTopicIsTheCalibration) {
  if (const std::string why = writer_missing(); !why.empty()) GTEST_SKIP() << why;
  UNO_REQUIRE_SEQUENCE(kitti, "kitti06_0000_0050");
  ScratchDir dir("rosbag_camera_info");
  const auto bag = dir / "info.bag";
  const CommandResult written = write_bag(kitti, bag, "mono8 --camera-info --frames " + std::to_string(kFrames));
  ASSERT_EQ(written.exit_code, 0) << written.output;
  const std::string quiet = " --quiet --max-frames " + std::to_string(kFrames) + " --out ";
  const CommandResult from_folder = run_uno("run " + kitti.string() + quiet + (dir / "folder.txt").string());
  ASSERT_EQ(from_folder.exit_code, 0) << from_folder.output;
  const CommandResult from_bag = run_uno("run " + bag.string() + quiet + (dir / "bag.txt").string());
  ASSERT_EQ(from_bag.exit_code, 0) << from_bag.output;
  EXPECT_FALSE(read_text(dir / "folder.txt").empty());
  EXPECT_EQ(read_text(dir / "bag.txt"), read_text(dir / "folder.txt")) << "CameraInfo gave another calibration";
  const CommandResult described = run_uno("run " + bag.string() + " --max-frames 1 --out " +
                                          (dir / "one.txt").string());
  EXPECT_NE(described.output.find("fx=707.0912"), std::string::npos) << described.output;
}

TEST(RosbagCli, DamagedOrAmbiguousBagsFailClearly) {
  if (const std::string why = writer_missing(); !why.empty()) GTEST_SKIP() << why;
  UNO_REQUIRE_SEQUENCE(kitti, "kitti06_0000_0050");
  ScratchDir dir("rosbag_errors");
  const std::string calib = " --calib " + (kitti / "calib.txt").string() + " --quiet";
  const auto good = dir / "good.bag";
  ASSERT_EQ(write_bag(kitti, good, "mono8 --frames 4").exit_code, 0);

  const CommandResult no_calib = run_uno("run " + good.string());
  EXPECT_EQ(no_calib.exit_code, 2) << no_calib.output;
  EXPECT_NE(no_calib.output.find("needs --calib"), std::string::npos) << no_calib.output;

  const CommandResult no_topic = run_uno("run " + good.string() + calib + " --image-topic /cam1/image_raw");
  EXPECT_EQ(no_topic.exit_code, 2) << no_topic.output;
  EXPECT_NE(no_topic.output.find("/cam0/image_raw (sensor_msgs/Image)"), std::string::npos) << no_topic.output;

  const auto two = dir / "two.bag";
  ASSERT_EQ(write_bag(kitti, two, "mono8 --frames 3 --extra-topic /cam1/image_raw").exit_code, 0);
  const CommandResult ambiguous = run_uno("run " + two.string() + calib);
  EXPECT_EQ(ambiguous.exit_code, 2) << ambiguous.output;
  EXPECT_NE(ambiguous.output.find("--image-topic"), std::string::npos) << ambiguous.output;
  EXPECT_EQ(run_uno("run " + two.string() + calib + " --image-topic /cam1/image_raw").exit_code, 0);

  for (const char* compression : {"bz2", "lz4"}) {
    const auto packed = dir / (std::string(compression) + ".bag");
    ASSERT_EQ(write_bag(kitti, packed, std::string("mono8 --frames 3 --compression ") + compression).exit_code, 0);
    const CommandResult refused = run_uno("run " + packed.string() + calib);
    EXPECT_EQ(refused.exit_code, 3) << refused.output;
    EXPECT_NE(refused.output.find(std::string("compressed (") + compression + ")"), std::string::npos)
        << refused.output;
  }

  // Cut short (a power loss while recording): no index at the end.
  const std::string bytes = read_text(good);
  const auto cut = dir / "cut.bag";
  std::ofstream(cut, std::ios::binary) << bytes.substr(0, bytes.size() / 2);
  const CommandResult truncated = run_uno("run " + cut.string() + calib);
  EXPECT_EQ(truncated.exit_code, 3) << truncated.output;
  EXPECT_NE(truncated.output.find("no index"), std::string::npos) << truncated.output;

  // A chunk's record lengths overwritten: the reader names the chunk.
  std::string damaged = bytes;
  const std::size_t chunk = damaged.find("op=\x05");
  ASSERT_NE(chunk, std::string::npos);
  const std::size_t records = damaged.find("op=", chunk + 4);  // the first record inside the chunk
  ASSERT_NE(records, std::string::npos);
  for (std::size_t i = records - 8; i < records - 4; ++i) damaged[i] = '\xff';
  const auto corrupt = dir / "corrupt.bag";
  std::ofstream(corrupt, std::ios::binary) << damaged;
  const CommandResult bad = run_uno("run " + corrupt.string() + calib);
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  EXPECT_NE(bad.output.find("corrupt"), std::string::npos) << bad.output;

  const auto not_bag = dir / "not.bag";
  std::ofstream(not_bag) << "hello";
  EXPECT_EQ(run_uno("run " + not_bag.string() + calib).exit_code, 3);
}

}  // namespace
}  // namespace uno::test
