// The odometry reaches its pose expert only through the PoseExpert seam:
// the tests' oracle (ground truth, tests/support/oracle_expert.hpp) stands
// in for the geometric expert, and what it answers is what the odometry
// initialises from, waits for, or poses rotation-only frames with.
#include <cmath>
#include <cstdio>
#include <memory>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "support/oracle_expert.hpp"
#include "uno/tools/synthetic.hpp"
#include "visual_odometry_run.hpp"
#include "vo/visual_odometry.hpp"
#include "vo_harness.hpp"

namespace uno::test {
namespace {

constexpr double kFocalPx = 500.0;

std::unique_ptr<SyntheticSequence> drone(int frames) { return sequence_of(MotionProfile::kDrone, frames); }

double rotation_angle_rad(const Mat3& R_a, const Mat3& R_b) { return so3_log(R_a.transpose() * R_b).norm(); }

ExpertConfig expert_config(int max_points) {
  ExpertConfig config;
  config.max_points = max_points;
  config.inlier_threshold_norm = 1.0 / kFocalPx;
  config.min_inliers = 20;
  return config;
}

// Points in front of the reference camera seen from both frames, the
// first `outliers` of them replaced by random positions in the current one.
struct Edge {
  std::vector<Vec2> xy_ref, xy_cur;
};

Edge make_edge(const Trajectory& gt, std::uint64_t ref, std::uint64_t cur, int points, int outliers) {
  Prng prng(17);
  Edge edge;
  const SE3 T_cur_ref = gt[cur].T_world_cam.inverse() * gt[ref].T_world_cam;
  while (static_cast<int>(edge.xy_ref.size()) < points) {
    const Vec3 p_ref((2.0 * prng.uniform01() - 1.0), (2.0 * prng.uniform01() - 1.0), 2.0 + 6.0 * prng.uniform01());
    const Vec3 p_cur = T_cur_ref * p_ref;
    if (p_cur.z() <= 0.1) continue;
    edge.xy_ref.push_back(p_ref.head<2>() / p_ref.z());
    edge.xy_cur.push_back(p_cur.head<2>() / p_cur.z());
  }
  for (int i = 0; i < outliers; ++i) edge.xy_cur[i] = Vec2(prng.uniform01() - 0.5, prng.uniform01() - 0.5);
  return edge;
}

PoseHypothesis propose(OracleExpert& oracle, const Edge& edge, std::uint64_t ref, std::uint64_t cur,
                       std::vector<std::uint8_t>* mask) {
  ExpertInput input;
  input.ref_frame_index = ref;
  input.cur_frame_index = cur;
  input.xy_ref = edge.xy_ref;
  input.xy_cur = edge.xy_cur;
  mask->assign(edge.xy_ref.size(), 0xAA);
  return oracle.propose(input, *mask);
}

TEST(OracleExpert, AnswersTheTrueEdgeAndKeepsTheTrueCorrespondences) {
  auto sequence = drone(40);
  ASSERT_TRUE(sequence);
  const Trajectory& gt = sequence->groundtruth();
  OracleExpert oracle(gt, OracleBehaviour{});
  ASSERT_TRUE(oracle.configure(expert_config(300)).ok());
  constexpr int kOutliers = 30;
  const Edge edge = make_edge(gt, 5, 25, 300, kOutliers);
  std::vector<std::uint8_t> mask;
  const PoseHypothesis h = propose(oracle, edge, 5, 25, &mask);
  ASSERT_EQ(h.status, ExpertStatus::kPose) << h.reason;
  const SE3 T_cur_ref = gt[25].T_world_cam.inverse() * gt[5].T_world_cam;
  EXPECT_LT(rotation_angle_rad(h.R_cur_ref, T_cur_ref.rotation()), 1e-12);
  ASSERT_TRUE(h.scale.has_value());
  EXPECT_NEAR(*h.scale, T_cur_ref.translation().norm(), 1e-12);
  EXPECT_LT((*h.scale * h.t_cur_ref - T_cur_ref.translation()).norm(), 1e-12);
  EXPECT_EQ(h.points, 300);
  EXPECT_EQ(h.inliers, 300 - kOutliers);
  for (int i = 0; i < 300; ++i) EXPECT_EQ(mask[i], i < kOutliers ? 0 : 1) << i;
  EXPECT_GT(h.median_parallax_deg, 1.0);
}

TEST(OracleExpert, FailsAsToldWithAnEmptyMask) {
  auto sequence = drone(40);
  ASSERT_TRUE(sequence);
  const Trajectory& gt = sequence->groundtruth();
  OracleBehaviour behaviour;
  behaviour.first_answered_frame = 20;
  behaviour.fail_period = 2;
  OracleExpert oracle(gt, behaviour);
  ASSERT_TRUE(oracle.configure(expert_config(300)).ok());
  const Edge early = make_edge(gt, 0, 10, 100, 0);
  const Edge late = make_edge(gt, 0, 30, 100, 0);
  std::vector<std::uint8_t> mask;
  PoseHypothesis h = propose(oracle, early, 0, 10, &mask);  // call 1: before frame 20
  EXPECT_EQ(h.status, ExpertStatus::kNoAnswer);
  EXPECT_FALSE(h.answered());
  EXPECT_EQ(mask, std::vector<std::uint8_t>(100, 0));
  h = propose(oracle, late, 0, 30, &mask);  // call 2: every second call fails
  EXPECT_EQ(h.status, ExpertStatus::kNoAnswer);
  h = propose(oracle, late, 0, 30, &mask);  // call 3
  EXPECT_EQ(h.status, ExpertStatus::kPose);
  EXPECT_EQ(oracle.calls(), 3);
  EXPECT_EQ(oracle.answers(), 1);
}

struct ExpertRun : VoRun {
  // First frame the odometry tracks (the initialisation frame), if any.
  std::optional<std::uint64_t> first_tracked() const {
    for (const PoseEstimate& e : sink.estimates) {
      if (e.state == TrackingState::kTracking) return e.index;
    }
    return std::nullopt;
  }
};

ExpertRun run_with_expert(SyntheticSequence& sequence, PoseExpert& expert) {
  ExpertRun run;
  VisualOdometry vo(sequence.camera(), nullptr, &expert);
  run_visual_odometry(vo, sequence, OdometryConfig{}, &run);
  return run;
}

// With the true edge the odometry initialises, tracks every frame, and
// keeps the profile's accuracy.
TEST(VoWithOracleExpert, InitialisesFromTheOraclesAnswer) {
  constexpr int kFrames = 60;
  auto sequence = drone(kFrames);
  ASSERT_TRUE(sequence);
  OracleExpert oracle(sequence->groundtruth(), OracleBehaviour{});
  const ExpertRun run = run_with_expert(*sequence, oracle);
  EXPECT_EQ(oracle.configures(), 1);
  EXPECT_GT(oracle.answers(), 0);
  ASSERT_TRUE(run.first_tracked().has_value()) << run.summary;
  EXPECT_EQ(run.sink.estimates.size(), static_cast<std::size_t>(kFrames));
  EXPECT_EQ(run.stats.without_pose, 0u) << run.summary;
  auto ate = ate_sim3(run.sink.trajectory(), sequence->groundtruth());
  ASSERT_TRUE(ate.ok()) << ate.error().message;
  const double path = path_length_m(sequence->groundtruth());
  std::printf("[ drone, oracle expert ] initialised at frame %llu  ATE %.5f m  path %.2f m  %s\n",
              static_cast<unsigned long long>(*run.first_tracked()), ate->rmse_m, path, run.summary.c_str());
  EXPECT_LE(ate->rmse_m, 0.005 * path);
}

// An oracle that has no answer before frame K holds the initialisation
// back until K, though the frames before had parallax enough.
TEST(VoWithOracleExpert, AnOracleThatFailsMakesTheInitialisationWait) {
  constexpr int kFrames = 60;
  auto answering = drone(kFrames);
  ASSERT_TRUE(answering);
  OracleExpert always(answering->groundtruth(), OracleBehaviour{});
  const std::optional<std::uint64_t> prompt = run_with_expert(*answering, always).first_tracked();
  ASSERT_TRUE(prompt.has_value());

  auto sequence = drone(kFrames);
  ASSERT_TRUE(sequence);
  OracleBehaviour late;
  late.first_answered_frame = *prompt + 8;
  OracleExpert oracle(sequence->groundtruth(), late);
  const ExpertRun run = run_with_expert(*sequence, oracle);
  ASSERT_TRUE(run.first_tracked().has_value()) << run.summary;
  EXPECT_GE(*run.first_tracked(), late.first_answered_frame);
  EXPECT_GT(oracle.calls(), oracle.answers());
  for (const PoseEstimate& e : run.sink.estimates) {
    if (e.index < late.first_answered_frame) {
      EXPECT_NE(e.state, TrackingState::kTracking) << e.index;
    }
  }
}

// Rotation-only answers never initialise, and every frame is posed with
// the oracle's rotation: exactly the true rotation relative to the
// reference frame. When the reference fades out of view, the frame that
// restarts it keeps the rotation it has (the last answer's, which the
// frame before it got too); the frames after it turn from there.
TEST(VoWithOracleExpert, RotationOnlyAnswersPoseTheFramesWithTheOraclesRotation) {
  constexpr int kFrames = 40;
  auto sequence = drone(kFrames);
  ASSERT_TRUE(sequence);
  OracleBehaviour behaviour;
  behaviour.rotation_only = true;
  OracleExpert oracle(sequence->groundtruth(), behaviour);
  const ExpertRun run = run_with_expert(*sequence, oracle);
  EXPECT_FALSE(run.first_tracked().has_value()) << run.summary;
  const std::vector<PoseEstimate>& e = run.sink.estimates;
  ASSERT_EQ(e.size(), static_cast<std::size_t>(kFrames));
  const Trajectory& gt = sequence->groundtruth();
  auto R_true = [&](std::size_t i) { return gt[i].T_world_cam.rotation(); };
  std::size_t reference = 0;
  int exact = 0;
  int restarts = 0;
  for (std::size_t i = 1; i < e.size(); ++i) {
    ASSERT_TRUE(e[i].has_pose()) << i;
    if (e[i].T_world_cam.rotation() == e[i - 1].T_world_cam.rotation()) {
      reference = i;
      ++restarts;
      continue;
    }
    const Mat3 R_expected = e[reference].T_world_cam.rotation() * R_true(reference).transpose() * R_true(i);
    EXPECT_LT(rotation_angle_rad(e[i].T_world_cam.rotation(), R_expected), 1e-9) << "frame " << i;
    ++exact;
  }
  std::printf("[ drone, rotation-only oracle ] %d frame(s) posed by the oracle's rotation, %d restart(s)\n", exact,
              restarts);
  EXPECT_GE(exact, kFrames / 2);
  EXPECT_GT(rotation_angle_rad(R_true(0), R_true(kFrames - 1)), 0.05)
      << "the drone never turned: the test checks nothing";
}

}  // namespace
}  // namespace uno::test
