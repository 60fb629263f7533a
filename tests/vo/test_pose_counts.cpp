// OdometryStats' split of the frames with a pose into real estimates and
// placeholders (issue 28: a run that never initialised reported every
// rotation-only pose at the origin as a pose).
#include <memory>

#include <gtest/gtest.h>

#include "blackout_source.hpp"
#include "uno/tools/synthetic.hpp"
#include "vo/vo_params.hpp"
#include "vo_harness.hpp"

namespace uno::test {
namespace {

Result<VoRun> run_profile(MotionProfile profile, int frames, const OdometryConfig& config = {}) {
  SyntheticConfig synthetic;
  synthetic.profile = profile;
  synthetic.frames = frames;
  auto sequence = SyntheticSequence::create(synthetic);
  if (!sequence) return sequence.error();
  return run_vo(**sequence, config);
}

void expect_pose_counts_add_up(const VoRun& run) {
  const OdometryStats& s = run.stats;
  EXPECT_EQ(s.with_pose, s.estimated + s.before_initialisation + s.predicted) << run.summary;
  EXPECT_EQ(s.with_pose + s.without_pose, s.frames) << run.summary;
  EXPECT_EQ(run.sink.estimates.size(), s.frames) << "one estimate per frame";
}

// The frames the initialisation waited for are posed by PnP once the map
// exists, and the reference anchors it: every pose is an estimate.
TEST(VoPoseCounts, EveryFrameOfATrackedRunIsEstimated) {
  constexpr int kFrames = 40;
  auto run = run_profile(MotionProfile::kDrone, kFrames);
  ASSERT_TRUE(run.ok()) << run.error().message;
  expect_pose_counts_add_up(*run);
  EXPECT_GT(run->stats.keyframes, 0u);
  EXPECT_EQ(run->stats.estimated, static_cast<std::uint64_t>(kFrames)) << run->summary;
  EXPECT_EQ(run->stats.before_initialisation, 0u) << run->summary;
  EXPECT_NE(run->summary.find(", 40 frame(s) tracked, 0 frame(s) predicted only"), std::string::npos) << run->summary;
}

// 16 features never initialise: each pose is a rotation-only placeholder
// at the origin, and none counts as an estimate.
TEST(VoPoseCounts, ARunThatNeverInitialisesHasNoEstimate) {
  constexpr int kFrames = 20;
  OdometryConfig config;
  config.max_features = 16;
  auto run = run_profile(MotionProfile::kCar, kFrames, config);
  ASSERT_TRUE(run.ok()) << run.error().message;
  expect_pose_counts_add_up(*run);
  EXPECT_EQ(run->stats.keyframes, 0u);
  EXPECT_EQ(run->stats.estimated, 0u) << run->summary;
  EXPECT_EQ(run->stats.before_initialisation, static_cast<std::uint64_t>(kFrames)) << run->summary;
  for (const PoseEstimate& e : run->sink.estimates) {
    EXPECT_TRUE(e.has_pose());
    EXPECT_EQ(e.T_world_cam.translation(), Vec3::Zero()) << "frame " << e.index;
  }
  EXPECT_NE(run->summary.find(", 0 frame(s) tracked"), std::string::npos) << run->summary;
}

// A camera turning on the spot gives no parallax: the pending ring fills
// and its oldest frames leave with their rotation, as placeholders too.
TEST(VoPoseCounts, PureRotationBeyondThePendingRingIsPlaceholders) {
  constexpr int kFrames = 80;
  auto run = run_profile(MotionProfile::kRotation, kFrames);
  ASSERT_TRUE(run.ok()) << run.error().message;
  expect_pose_counts_add_up(*run);
  EXPECT_EQ(run->stats.estimated, 0u) << run->summary;
  EXPECT_EQ(run->stats.before_initialisation, static_cast<std::uint64_t>(kFrames)) << run->summary;
}

// Lost on a long blank stretch: the motion model's frames are placeholders
// (predicted only), and the re-initialised map's frames are estimates again.
TEST(VoPoseCounts, PredictedFramesAreNotEstimates) {
  constexpr std::uint64_t kFrames = 80;
  constexpr std::uint64_t kFirstBlank = 30;
  constexpr std::uint64_t kBlankFrames = vo_params::kMaxPredictedFrames + 2;
  SyntheticConfig synthetic;
  synthetic.profile = MotionProfile::kCar;
  synthetic.frames = static_cast<int>(kFrames);
  auto sequence = SyntheticSequence::create(synthetic);
  ASSERT_TRUE(sequence.ok()) << sequence.error().message;
  BlackoutSource source(**sequence, kFirstBlank, kBlankFrames);
  auto run = run_vo(source);
  ASSERT_TRUE(run.ok()) << run.error().message;
  expect_pose_counts_add_up(*run);
  EXPECT_EQ(run->stats.reinitialisations, 1u) << run->summary;
  EXPECT_EQ(run->stats.predicted, static_cast<std::uint64_t>(vo_params::kMaxPredictedFrames)) << run->summary;
  EXPECT_LE(run->stats.estimated, kFrames - run->stats.predicted) << run->summary;
  EXPECT_GE(run->stats.estimated, kFrames - kBlankFrames) << run->summary;
}

}  // namespace
}  // namespace uno::test
