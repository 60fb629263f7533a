#include "uno/tools/trajectory_io.hpp"

#include <gtest/gtest.h>

#include "eval_test_util.hpp"
#include "support/test_data.hpp"

namespace uno {
namespace {

using test::ScratchDir;

TEST(TrajectoryFormatName, ParsesKnownNamesOnly) {
  EXPECT_EQ(*parse_trajectory_format("tum"), TrajectoryFormat::kTum);
  EXPECT_EQ(*parse_trajectory_format("kitti"), TrajectoryFormat::kKitti);
  const Result<TrajectoryFormat> bad = parse_trajectory_format("euroc");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kUsage);
  EXPECT_NE(bad.error().message.find("euroc"), std::string::npos);
}

TEST(TrajectoryIo, TumRoundTripKeepsExactNanosecondsAndPoses) {
  ScratchDir dir("eval");
  // EuRoC-like stamps: 1.4e9 s with nanosecond digits, 50 ms apart.
  const Trajectory written = test::random_walk(7, 40, 1403715273262142976, 50'000'017);
  ASSERT_TRUE(write_trajectory(dir / "traj.txt", written, TrajectoryFormat::kTum).ok());
  const Result<Trajectory> read = read_trajectory(dir / "traj.txt", TrajectoryFormat::kTum);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ((*read)[i].t_ns, written[i].t_ns);
    test::expect_pose_near_9_decimals((*read)[i].T_world_cam, written[i].T_world_cam);
  }
  EXPECT_EQ(*detect_trajectory_format(dir / "traj.txt"), TrajectoryFormat::kTum);
}

TEST(TrajectoryIo, KittiRoundTripKeepsPosesAndNumbersFramesBySecond) {
  ScratchDir dir("eval");
  const Trajectory written = test::random_walk(8, 30, 0, kNsPerSecond);
  ASSERT_TRUE(write_trajectory(dir / "poses.txt", written, TrajectoryFormat::kKitti).ok());
  const Result<Trajectory> read = read_trajectory(dir / "poses.txt", TrajectoryFormat::kKitti);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->size(), written.size());
  for (std::size_t i = 0; i < written.size(); ++i) {
    EXPECT_EQ((*read)[i].t_ns, static_cast<TimeNs>(i) * kNsPerSecond);
    test::expect_pose_near_9_decimals((*read)[i].T_world_cam, written[i].T_world_cam);
  }
  EXPECT_EQ(*detect_trajectory_format(dir / "poses.txt"), TrajectoryFormat::kKitti);
}

TEST(TrajectoryIo, TumLinePrintsCanonicalQuaternionAndExactTime) {
  // qw < 0 in, qw >= 0 out: q and -q are the same rotation.
  const Quat q = Quat(-0.5, 0.5, -0.5, 0.5);
  const StampedPose pose{1305031102175304000, SE3(q, Vec3(1.5, -2.25, 3.0))};
  char line[kMaxPoseLineChars + 1];
  const int n = format_pose_line(line, sizeof line, pose, TrajectoryFormat::kTum);
  ASSERT_GT(n, 0);
  EXPECT_STREQ(line,
               "1305031102.175304000 1.500000000 -2.250000000 3.000000000 -0.500000000 0.500000000 -0.500000000 "
               "0.500000000");
  EXPECT_EQ(format_pose_line(line, 20, pose, TrajectoryFormat::kTum), -1);
}

TEST(TrajectoryIo, TumReaderSkipsCommentsNormalisesQuaternionsAndAcceptsCommas) {
  ScratchDir dir("eval");
  test::write_text(dir / "gt.txt",
                   "# timestamp tx ty tz qx qy qz qw\n"
                   "\n"
                   "1403715273.262142976 1 2 3 0 0 0 2\n"
                   "   # indented comment\n"
                   "1403715273.312142976,4,5,6,0,0,0.7071067811865476,0.7071067811865476\r\n");
  const Result<Trajectory> read = read_trajectory(dir / "gt.txt", TrajectoryFormat::kTum);
  ASSERT_TRUE(read.ok()) << read.error().message;
  ASSERT_EQ(read->size(), 2u);
  EXPECT_EQ((*read)[0].t_ns, 1403715273262142976);
  EXPECT_LT(((*read)[0].T_world_cam.rotation() - Mat3::Identity()).norm(), 1e-15);  // (0,0,0,2) -> identity
  EXPECT_NEAR((*read)[1].T_world_cam.rotation()(1, 0), 1.0, 1e-12);                // 90 deg about z
  EXPECT_EQ((*read)[1].T_world_cam.translation(), Vec3(4, 5, 6));
}

TEST(TrajectoryIo, KittiReaderReorthonormalisesRoundedRotations) {
  ScratchDir dir("eval");
  // A rotation about y printed with 6 significant digits, as KITTI does.
  test::write_text(dir / "poses.txt",
                   "9.998621e-01 0.000000e+00 1.660567e-02 1.0e+00 0 1 0 2 -1.660567e-02 0 9.998621e-01 3\n");
  const Result<Trajectory> read = read_trajectory(dir / "poses.txt", TrajectoryFormat::kKitti);
  ASSERT_TRUE(read.ok()) << read.error().message;
  const Mat3& R = (*read)[0].T_world_cam.rotation();
  EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-14);
  EXPECT_NEAR(R(0, 2), 1.660567e-02, 1e-6);
  EXPECT_EQ((*read)[0].T_world_cam.translation(), Vec3(1, 2, 3));
}

struct MalformedCase {
  const char* text;
  TrajectoryFormat format;
  const char* where;   // expected "FILE:LINE" suffix
  const char* reason;  // a word of the message
};

TEST(TrajectoryIo, MalformedFilesNameFileAndLine) {
  const MalformedCase cases[] = {
      {"# c\n0 1 2 3 0 0 0 1\n1 1 2 3 0 0 1\n", TrajectoryFormat::kTum, "bad.txt:3: ", "found 7"},
      {"0 1 2 3 0 0 0 1 9\n", TrajectoryFormat::kTum, "bad.txt:1: ", "found 9"},
      {"0 1 2 3 0 0 0 0\n", TrajectoryFormat::kTum, "bad.txt:1: ", "quaternion"},
      {"\n\n0 1 2 3 nan 0 0 1\n", TrajectoryFormat::kTum, "bad.txt:3: ", "quaternion"},
      {"0 1 2 3 0 0 0 1\n1 1 two 3 0 0 0 1\n", TrajectoryFormat::kTum, "bad.txt:2: ", "'two'"},
      {"1.2.3 1 2 3 0 0 0 1\n", TrajectoryFormat::kTum, "bad.txt:1: ", "timestamp"},
      {"0 1 inf 3 0 0 0 1\n", TrajectoryFormat::kTum, "bad.txt:1: ", "position"},
      {"1 0 0 0 0 1 0 0 0 0 1\n", TrajectoryFormat::kKitti, "bad.txt:1: ", "found 11"},
      {"1 0 0 0 0 1 0 0 0 0 1 0\n2 0 0 0 0 1 0 0 0 0 1 0\n", TrajectoryFormat::kKitti, "bad.txt:2: ", "rotation"},
      {"1 0 0 0 0 1 0 0 0 0 -1 0\n", TrajectoryFormat::kKitti, "bad.txt:1: ", "rotation"},  // a mirror
  };
  ScratchDir dir("eval");
  for (const MalformedCase& c : cases) {
    const std::string path = dir / "bad.txt";
    test::write_text(path, c.text);
    const Result<Trajectory> read = read_trajectory(path, c.format);
    ASSERT_FALSE(read.ok()) << c.text;
    EXPECT_EQ(read.error().code, ErrorCode::kInput) << c.text;
    EXPECT_NE(read.error().message.find(c.where), std::string::npos) << read.error().message;
    EXPECT_NE(read.error().message.find(c.reason), std::string::npos) << read.error().message;
  }
}

TEST(TrajectoryIo, MissingFileAndUndetectableFormatAreInputErrors) {
  ScratchDir dir("eval");
  const Result<Trajectory> missing = read_trajectory(dir / "nope.txt", TrajectoryFormat::kTum);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kInput);
  EXPECT_NE(missing.error().message.find("nope.txt"), std::string::npos);

  test::write_text(dir / "six.txt", "# header\n1 2 3 4 5 6\n");
  const Result<TrajectoryFormat> six = detect_trajectory_format(dir / "six.txt");
  ASSERT_FALSE(six.ok());
  EXPECT_NE(six.error().message.find("six.txt:2: "), std::string::npos) << six.error().message;

  test::write_text(dir / "empty.txt", "# nothing\n");
  EXPECT_FALSE(detect_trajectory_format(dir / "empty.txt").ok());
  const Result<Trajectory> empty = read_trajectory(dir / "empty.txt", TrajectoryFormat::kTum);
  ASSERT_TRUE(empty.ok());
  EXPECT_TRUE(empty->empty());
}

TEST(TrajectoryIo, WriteToUnopenablePathNamesIt) {
  const Status status = write_trajectory("/nonexistent-dir/x/traj.txt", {}, TrajectoryFormat::kTum);
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("/nonexistent-dir/x/traj.txt"), std::string::npos);
}

TEST(TrajectoryIo, ReadsSharedEuRoCGroundTruthWithExactStamps) {
  UNO_REQUIRE_SEQUENCE(seq, "euroc_v101_first95");
  const Result<Trajectory> gt = read_trajectory(seq / "groundtruth.txt", TrajectoryFormat::kTum);
  ASSERT_TRUE(gt.ok()) << gt.error().message;
  ASSERT_FALSE(gt->empty());
  EXPECT_EQ(gt->front().t_ns, 1403715273262143135);  // first data line of the file
  for (std::size_t i = 1; i < gt->size(); ++i) EXPECT_GT((*gt)[i].t_ns, (*gt)[i - 1].t_ns);
}

}  // namespace
}  // namespace uno
