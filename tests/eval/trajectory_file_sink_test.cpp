#include <gtest/gtest.h>

#include "eval_test_util.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_data.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno {
namespace {

using test::ScratchDir;

PoseEstimate estimate_of(const StampedPose& pose, std::uint64_t index, TrackingState state) {
  PoseEstimate e;
  e.index = index;
  e.t_ns = pose.t_ns;
  e.state = state;
  e.T_world_cam = pose.T_world_cam;
  return e;
}

TEST(TrajectoryFileSink, EachPoseIsOnDiskAsSoonAsWriteReturns) {
  ScratchDir dir("eval");
  const std::string path = dir / "live.txt";
  const Trajectory poses = test::random_walk(3, 6, 1403715273262142976, 50'000'000);
  Result<std::unique_ptr<TrajectoryFileSink>> sink = TrajectoryFileSink::open(path, TrajectoryFormat::kTum);
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    ASSERT_TRUE((*sink)->write(estimate_of(poses[i], i, TrackingState::kTracking)).ok());
    // Read back with the sink still open: nothing may sit in a buffer.
    const Result<Trajectory> so_far = read_trajectory(path, TrajectoryFormat::kTum);
    ASSERT_TRUE(so_far.ok()) << so_far.error().message;
    ASSERT_EQ(so_far->size(), i + 1);
    EXPECT_EQ(so_far->back().t_ns, poses[i].t_ns);
    test::expect_pose_near_9_decimals(so_far->back().T_world_cam, poses[i].T_world_cam);
  }
}

TEST(TrajectoryFileSink, SkipsFramesWithoutPoseAndMatchesWriteTrajectoryBytes) {
  ScratchDir dir("eval");
  const Trajectory poses = test::random_walk(4, 8, 0, 33'333'333);
  for (const TrajectoryFormat format : {TrajectoryFormat::kTum, TrajectoryFormat::kKitti}) {
    Trajectory kept;
    {
      auto sink = TrajectoryFileSink::open(dir / "sink.txt", format);
      ASSERT_TRUE(sink.ok());
      for (std::size_t i = 0; i < poses.size(); ++i) {
        const TrackingState state = i % 3 == 0 ? TrackingState::kNoEstimate : TrackingState::kTracking;
        ASSERT_TRUE((*sink)->write(estimate_of(poses[i], i, state)).ok());
        if (state != TrackingState::kNoEstimate) kept.push_back(poses[i]);
      }
      ASSERT_TRUE((*sink)->flush().ok());
    }
    ASSERT_TRUE(write_trajectory(dir / "batch.txt", kept, format).ok());
    EXPECT_EQ(test::read_text(dir / "sink.txt"), test::read_text(dir / "batch.txt"));
    EXPECT_EQ(test::lines_of(test::read_text(dir / "sink.txt")).size(), kept.size());
  }
}

TEST(TrajectoryFileSink, WriteDoesNotAllocate) {
  ScratchDir dir("eval");
  auto sink = TrajectoryFileSink::open(dir / "sink.txt", TrajectoryFormat::kTum);
  ASSERT_TRUE(sink.ok());
  const Trajectory poses = test::random_walk(5, 20, 0, 50'000'000);
  int failures = 0;
  const std::size_t before = test::allocation_count();
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (!(*sink)->write(estimate_of(poses[i], i, TrackingState::kTracking)).ok()) ++failures;
  }
  const std::size_t after = test::allocation_count();
  EXPECT_EQ(failures, 0);
  EXPECT_EQ(after, before);
  EXPECT_EQ(test::lines_of(test::read_text(dir / "sink.txt")).size(), poses.size());
}

TEST(TrajectoryFileSink, OpenErrorNamesThePath) {
  auto sink = TrajectoryFileSink::open("/nonexistent-dir/run/traj.txt", TrajectoryFormat::kTum);
  ASSERT_FALSE(sink.ok());
  EXPECT_NE(sink.error().message.find("/nonexistent-dir/run/traj.txt"), std::string::npos);
}

}  // namespace
}  // namespace uno
