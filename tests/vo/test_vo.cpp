// End-to-end accuracy of the monocular front-end: the project's synthetic
// sequences (exact ground truth) and, when present, the shared real clips.
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "blackout_source.hpp"
#include "hold_source.hpp"
#include "prefix_source.hpp"
#include "support/allocation_counter.hpp"
#include "support/short_run.hpp"
#include "support/test_data.hpp"
#include "uno/tools/dataset.hpp"
#include "uno/tools/synthetic.hpp"
#include "vo/vo_params.hpp"
#include "vo_harness.hpp"

namespace uno::test {
namespace {

// Issue target: ATE <= 0.5 % of the path length on every synthetic profile.
constexpr double kSyntheticAteFractionOfPath = 0.005;

constexpr int kProfileLength = 0;  // SyntheticConfig::frames: the profile's default length

// kProfileLength in a short run (support/short_run.hpp) is the profile's first frames.
Result<std::unique_ptr<SyntheticSequence>> synthetic_sequence(MotionProfile profile, int frames) {
  SyntheticConfig config;
  config.profile = profile;
  config.frames = frames;
  if (frames == kProfileLength && short_run()) config.frames = scenario_frames(default_frame_count(profile));
  return SyntheticSequence::create(config);
}

void expect_synthetic_accuracy(MotionProfile profile, const OdometryConfig& odometry = {}) {
  auto sequence = synthetic_sequence(profile, kProfileLength);
  ASSERT_TRUE(sequence.ok()) << sequence.error().message;
  auto run = run_vo(**sequence, odometry);
  ASSERT_TRUE(run.ok()) << run.error().message;
  const Trajectory& gt = (*sequence)->groundtruth();
  const Trajectory est = run->sink.trajectory();
  EXPECT_EQ(run->stats.without_pose, 0u) << run->summary;
  EXPECT_EQ(est.size(), gt.size());
  auto ate = ate_sim3(est, gt);
  ASSERT_TRUE(ate.ok()) << ate.error().message;
  const double path = path_length_m(gt);
  std::printf("[ synthetic %s ] frames %zu  ATE %.5f m  path %.2f m  (%.3f %%)  %s\n", to_string(profile), est.size(),
              ate->rmse_m, path, 100.0 * ate->rmse_m / path, run->summary.c_str());
  EXPECT_LE(ate->rmse_m, kSyntheticAteFractionOfPath * path);
}

TEST(VoSynthetic, Car) { expect_synthetic_accuracy(MotionProfile::kCar); }
TEST(VoSynthetic, Drone) { expect_synthetic_accuracy(MotionProfile::kDrone); }
TEST(VoSynthetic, Handheld) { expect_synthetic_accuracy(MotionProfile::kHandheld); }

// The window BA with its leaving keyframes marginalised (off by default;
// the figures against dropping them: bench/experiments/2026-12-18-marginalisation.md).
TEST(VoSynthetic, MarginalisedWindowKeepsTheAccuracy) {
  OdometryConfig config;
  config.marginalise_keyframes = true;
  for (MotionProfile profile : {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld})
    expect_synthetic_accuracy(profile, config);
}

// The back-end's purpose: the window bundle adjustment must lower the ATE
// of the front-end alone where the motion gives it parallax to work with.
// Measured (2026-12-18, with the affine track refinement): car 0.606 ->
// 0.053 m, drone 0.0058 -> 0.0032 m (before it: 1.53 -> 0.047, 0.024 ->
// 0.0066: the refinement removed most of the drone's front-end error).
constexpr double kBundleAdjustmentAteFactor = 0.7;
double synthetic_ate(MotionProfile profile, bool bundle_adjustment) {
  auto sequence = synthetic_sequence(profile, kProfileLength);
  if (!sequence.ok()) return -1.0;
  OdometryConfig config;
  config.bundle_adjustment = bundle_adjustment;
  auto run = run_vo(**sequence, config);
  if (!run.ok()) return -1.0;
  auto ate = ate_sim3(run->sink.trajectory(), (*sequence)->groundtruth());
  return ate.ok() ? ate->rmse_m : -1.0;
}

TEST(VoSynthetic, BundleAdjustmentLowersAteOnCarAndDrone) {
  for (MotionProfile profile : {MotionProfile::kCar, MotionProfile::kDrone}) {
    const double front_end = synthetic_ate(profile, false);
    const double with_ba = synthetic_ate(profile, true);
    std::printf("[ synthetic %s ] ATE front-end only %.5f m, with window BA %.5f m\n", to_string(profile), front_end,
                with_ba);
    ASSERT_GT(front_end, 0.0);
    ASSERT_GT(with_ba, 0.0);
    if (judged_in_full("the window BA's gain")) {
      EXPECT_LT(with_ba, kBundleAdjustmentAteFactor * front_end) << to_string(profile);
    }
  }
}

// The front-end's affine refinement against each track's first patch:
// measured (2026-12-18) synthetic drone 0.00658 -> 0.00321 m, handheld
// 0.00544 -> 0.00071 m (car 0.0474 -> 0.0529 m: its long forward tracks
// gain less, tests/frontend/test_klt_drift.cpp).
TEST(VoSynthetic, AffineRefinementLowersAteOnDroneAndHandheld) {
  for (MotionProfile profile : {MotionProfile::kDrone, MotionProfile::kHandheld}) {
    double ate_m[2] = {-1.0, -1.0};
    for (const bool refine : {false, true}) {
      auto sequence = synthetic_sequence(profile, kProfileLength);
      ASSERT_TRUE(sequence.ok());
      OdometryConfig config;
      config.affine_refinement = refine;
      auto run = run_vo(**sequence, config);
      ASSERT_TRUE(run.ok()) << run.error().message;
      auto ate = ate_sim3(run->sink.trajectory(), (*sequence)->groundtruth());
      ASSERT_TRUE(ate.ok()) << ate.error().message;
      ate_m[refine ? 1 : 0] = ate->rmse_m;
    }
    std::printf("[ synthetic %s ] ATE KLT only %.5f m, with affine refinement %.5f m\n", to_string(profile), ate_m[0],
                ate_m[1]);
    if (judged_in_full("the refinement's gain")) {
      EXPECT_LT(ate_m[1], 0.7 * ate_m[0]) << to_string(profile);
    }
  }
}

TEST(VoSynthetic, SameInputGivesTheSameBits) {
  SyntheticConfig config;
  config.profile = MotionProfile::kDrone;
  config.frames = 40;
  std::vector<PoseEstimate> first;
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto sequence = SyntheticSequence::create(config);
    ASSERT_TRUE(sequence.ok());
    auto run = run_vo(**sequence);
    ASSERT_TRUE(run.ok());
    if (attempt == 0) {
      first = run->sink.estimates;
      continue;
    }
    ASSERT_EQ(first.size(), run->sink.estimates.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
      EXPECT_EQ(first[i].state, run->sink.estimates[i].state);
      EXPECT_EQ(first[i].T_world_cam.matrix(), run->sink.estimates[i].T_world_cam.matrix()) << "frame " << i;
    }
  }
}

// The stage profile counts each stage where it ran: the pyramid every
// frame, KLT and the refinement from the second frame on, the corners at
// least at the reference, and every window solve; times are ordered.
TEST(VoSynthetic, StageProfileCountsEveryStageWhereItRan) {
  SyntheticConfig config;
  config.profile = MotionProfile::kDrone;
  config.frames = 30;
  auto sequence = SyntheticSequence::create(config);
  ASSERT_TRUE(sequence.ok());
  auto run = run_vo(**sequence);
  ASSERT_TRUE(run.ok());
  const auto stage = [&](VoStage s) { return run->stages[static_cast<std::size_t>(s)]; };
  EXPECT_EQ(stage(VoStage::kPyramid).runs, 30u);
  EXPECT_EQ(stage(VoStage::kKlt).runs, 29u);
  EXPECT_EQ(stage(VoStage::kAffineRefinement).runs, 29u);
  EXPECT_GE(stage(VoStage::kCorners).runs, 1u);
  EXPECT_EQ(stage(VoStage::kTemplates).runs, stage(VoStage::kCorners).runs);
  EXPECT_GT(stage(VoStage::kBundleSolve).runs, 0u);
  EXPECT_EQ(stage(VoStage::kDepthPrior).runs, 0u);  // no prior
  for (const StageTiming& t : run->stages) {
    EXPECT_LE(t.median_ms, t.p99_ms);
    EXPECT_LE(t.p99_ms, t.max_ms);
    EXPECT_LE(t.max_ms, t.total_ms + 1e-9);
  }
  EXPECT_GT(stage(VoStage::kKlt).total_ms, 0.0);
}

// The car over `frames` frames through the odometry, `config` at `threads` threads.
Result<VoRun> run_car(int frames, OdometryConfig config, int threads) {
  auto sequence = synthetic_sequence(MotionProfile::kCar, frames);
  if (!sequence) return sequence.error();
  config.threads = threads;
  return run_vo(**sequence, config);
}

// The back-end stage (threads >= 4: the window solve on its own thread,
// collected at the next frame) gives the inline run's estimates bit for
// bit; every frame comes out once, in index order, including a keyframe
// whose solve is still in flight when the stream ends (finish() collects it).
TEST(VoSynthetic, BackEndThreadGivesTheInlineBitsAndEveryFrameOnce) {
  constexpr int kFrames = 30;
  std::vector<PoseEstimate> inline_estimates;
  for (const int threads : {1, 4}) {
    auto run = run_car(kFrames, OdometryConfig{}, threads);
    ASSERT_TRUE(run.ok()) << run.error().message;
    const std::vector<PoseEstimate>& estimates = run->sink.estimates;
    ASSERT_EQ(estimates.size(), static_cast<std::size_t>(kFrames)) << "threads " << threads;
    for (std::size_t i = 0; i < estimates.size(); ++i) EXPECT_EQ(estimates[i].index, i) << "threads " << threads;
    EXPECT_TRUE(estimates.back().keyframe) << "car motion makes the last frame a keyframe: finish() must emit it";
    const char* backend = threads == 1 ? "(back-end inline: solve ms p50/p99/max " : "(back-end thread: solve ms p50/p99/max ";
    EXPECT_NE(run->summary.find(backend), std::string::npos) << run->summary;
    if (threads == 1) {
      inline_estimates = estimates;
      continue;
    }
    for (std::size_t i = 0; i < estimates.size(); ++i) {
      EXPECT_EQ(estimates[i].state, inline_estimates[i].state) << "frame " << i;
      EXPECT_EQ(estimates[i].keyframe, inline_estimates[i].keyframe) << "frame " << i;
      EXPECT_EQ(estimates[i].T_world_cam.matrix(), inline_estimates[i].T_world_cam.matrix()) << "frame " << i;
    }
  }
}

// The same with the photometric term in the window: its solve reads the
// keyframes' stored images on whichever thread runs it, and gives the same
// bits; the summary names the terms that ran.
TEST(VoSynthetic, PhotometricBackEndGivesTheSameBitsOnEveryThreadCount) {
  constexpr int kFrames = 12;
  OdometryConfig config;
  config.backend = WindowTerms::kBoth;
  std::vector<PoseEstimate> inline_estimates;
  for (const int threads : {1, 4}) {
    auto run = run_car(kFrames, config, threads);
    ASSERT_TRUE(run.ok()) << run.error().message;
    EXPECT_NE(run->summary.find("window terms: both (mean final cost per solve: reprojection "), std::string::npos)
        << run->summary;
    const std::vector<PoseEstimate>& estimates = run->sink.estimates;
    ASSERT_EQ(estimates.size(), static_cast<std::size_t>(kFrames));
    if (threads == 1) {
      inline_estimates = estimates;
      continue;
    }
    for (std::size_t i = 0; i < estimates.size(); ++i)
      EXPECT_EQ(estimates[i].T_world_cam.matrix(), inline_estimates[i].T_world_cam.matrix()) << "frame " << i;
  }
}

// The car over `frames` frames with [first, first + count) blank, through the odometry.
struct BlackoutRun {
  std::unique_ptr<SyntheticSequence> sequence;
  VoRun run;
};

Result<BlackoutRun> run_blackout(int frames, std::uint64_t first, std::uint64_t count) {
  auto sequence = synthetic_sequence(MotionProfile::kCar, frames);
  if (!sequence) return sequence.error();
  BlackoutSource source(**sequence, first, count);
  auto run = run_vo(source);
  if (!run) return run.error();
  return BlackoutRun{std::move(*sequence), std::move(*run)};
}

// Blank frames [first, first + count) move on at the speed the camera had before them.
void expect_speed_kept(const std::vector<PoseEstimate>& e, std::uint64_t first, std::uint64_t count) {
  auto position = [&](std::uint64_t i) { return e[i].T_world_cam.translation(); };
  const double step_before_m = (position(first - 1) - position(first - 2)).norm();
  ASSERT_GT(step_before_m, 0.0);
  for (std::uint64_t i = first; i < first + count; ++i) {
    EXPECT_NEAR((position(i) - position(i - 1)).norm(), step_before_m, 0.1 * step_before_m) << "frame " << i;
  }
}

// What a blackout run counted: re-initialisations, and frames given the prediction only.
void expect_counted(const VoRun& run, std::uint64_t reinitialisations, std::uint64_t predicted) {
  EXPECT_EQ(run.stats.reinitialisations, reinitialisations) << run.summary;
  EXPECT_EQ(run.stats.predicted, predicted) << run.summary;
}

// The run's ATE after Sim(3) is at most `share` of the path (and printed).
void expect_ate_within(const VoRun& run, const SyntheticSequence& sequence, std::uint64_t first, std::uint64_t count,
                       double share) {
  auto ate = ate_sim3(run.sink.trajectory(), sequence.groundtruth());
  ASSERT_TRUE(ate.ok()) << ate.error().message;
  const double path = path_length_m(sequence.groundtruth());
  std::printf("[ synthetic car, frames %llu-%llu blank ] ATE %.4f m  path %.2f m  %s\n",
              static_cast<unsigned long long>(first), static_cast<unsigned long long>(first + count - 1), ate->rmse_m,
              path, run.summary.c_str());
  EXPECT_LE(ate->rmse_m, share * path);
}

// A blank stretch (a lens cap) shorter than vo_params::kMaxPredictedFrames
// does not end the tracks: its frames get the motion model's pose, marked
// kPredicted, moving on at the speed the camera had, and the first frame
// after it is tracked from the last one before it, in the same map.
TEST(VoSynthetic, ABlankStretchIsBridgedWithoutReinitialisation) {
  constexpr std::uint64_t kFirstBlank = 30;
  constexpr std::uint64_t kBlankFrames = 4;
  constexpr int kFrames = 70;
  auto blackout = run_blackout(kFrames, kFirstBlank, kBlankFrames);
  ASSERT_TRUE(blackout.ok()) << blackout.error().message;
  const VoRun* run = &blackout->run;
  expect_counted(*run, 0, kBlankFrames);
  EXPECT_EQ(run->stats.without_pose, 0u) << run->summary;
  const std::vector<PoseEstimate>& e = run->sink.estimates;
  ASSERT_EQ(e.size(), static_cast<std::size_t>(kFrames));
  for (std::uint64_t i = kFirstBlank; i < kFirstBlank + kBlankFrames; ++i) {
    EXPECT_EQ(e[i].state, TrackingState::kPredicted) << "frame " << i;
  }
  expect_speed_kept(e, kFirstBlank, kBlankFrames);
  EXPECT_EQ(e[kFirstBlank + kBlankFrames].state, TrackingState::kTracking);
  EXPECT_NE(run->summary.find("predicted only (frames 30-33)"), std::string::npos) << run->summary;
  EXPECT_EQ(run->summary.find("warning"), std::string::npos) << run->summary;
  expect_ate_within(*run, *blackout->sequence, kFirstBlank, kBlankFrames, 0.01);
}

// Ten blank frames while the car turns: the constant-velocity prediction
// misses the first frame after them by more than KLT's reach, so the tracks
// are searched again (one image shift, then KLT, then PnP against their
// landmarks): the odometry re-localises in the same map and scale instead
// of re-initialising with a new one.
TEST(VoSynthetic, ALongBlankStretchIsRelocalisedNotReinitialised) {
  constexpr std::uint64_t kFirstBlank = 60;
  constexpr std::uint64_t kBlankFrames = 10;
  constexpr int kFrames = 100;
  auto blackout = run_blackout(kFrames, kFirstBlank, kBlankFrames);
  ASSERT_TRUE(blackout.ok()) << blackout.error().message;
  const VoRun* run = &blackout->run;
  expect_counted(*run, 0, kBlankFrames);
  EXPECT_EQ(run->stats.relocalisations, 1u) << run->summary;
  expect_ate_within(*run, *blackout->sequence, kFirstBlank, kBlankFrames, 0.01);
}

TEST(OdometryStats, PredictedShareWarnsPastItsLimit) {
  OdometryStats stats;
  stats.frames = 100;
  stats.predicted = 10;
  EXPECT_FALSE(predicted_share_exceeded(stats));
  stats.predicted = 11;
  EXPECT_TRUE(predicted_share_exceeded(stats));
  stats.frames = 0;
  stats.predicted = 0;
  EXPECT_FALSE(predicted_share_exceeded(stats));
}

// Tracking lost on a blank stretch too long to bridge: after
// kMaxPredictedFrames predicted frames the odometry re-initialises, and the
// frames until then move on at the speed the camera had rather than
// stopping dead (which would offset every later pose by the distance
// covered meanwhile).
TEST(VoSynthetic, LostTrackingCarriesTheSpeedUntilTheReinitialisation) {
  constexpr std::uint64_t kFirstBlank = 30;
  constexpr std::uint64_t kBlankFrames = vo_params::kMaxPredictedFrames + 2;
  constexpr int kFrames = 80;
  auto blackout = run_blackout(kFrames, kFirstBlank, kBlankFrames);
  ASSERT_TRUE(blackout.ok()) << blackout.error().message;
  const VoRun* run = &blackout->run;
  expect_counted(*run, 1, vo_params::kMaxPredictedFrames);
  // 12 of 80 frames: past kPredictedShareWarning.
  EXPECT_TRUE(predicted_share_exceeded(run->stats));
  EXPECT_NE(run->summary.find("(warning: more than 10 % of the frames)"), std::string::npos) << run->summary;
  EXPECT_EQ(run->stats.without_pose, 0u) << run->summary;
  const std::vector<PoseEstimate>& e = run->sink.estimates;
  ASSERT_EQ(e.size(), static_cast<std::size_t>(kFrames));
  expect_speed_kept(e, kFirstBlank, kBlankFrames);
  expect_ate_within(*run, *blackout->sequence, kFirstBlank, kBlankFrames, 0.02);
}

// Bad frames cost no allocation: the quality gate, the exposure
// compensation, the predicted frames and the tracks' restore all use
// buffers sized in configure().
TEST(VoSynthetic, BadFramesAllocateNothing) {
  constexpr int kFrames = 80;
  constexpr int kWarmUpFrames = 40;
  constexpr std::uint64_t kFirstBlack = 45, kBlackFrames = 3;
  constexpr std::uint64_t kFirstDark = 55, kDarkFrames = 5;
  auto sequence = synthetic_sequence(MotionProfile::kDrone, kFrames);
  ASSERT_TRUE(sequence.ok());
  auto odometry = Odometry::create((*sequence)->camera(), OdometryConfig{});
  ASSERT_TRUE(odometry.ok());
  struct Sink final : PoseSink {
    Status write(const PoseEstimate& e) override {
      predicted += e.state == TrackingState::kPredicted ? 1 : 0;
      return ok_status();
    }
    Status flush() override { return ok_status(); }
    int predicted = 0;
  } sink;
  const Camera& camera = (*sequence)->camera();
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(camera.width()) *
                                   static_cast<std::size_t>(camera.height()));
  const std::size_t probe = allocation_count();
  const std::vector<int> probe_buffer(64, 1);
  ASSERT_GT(allocation_count(), probe) << "the allocation counter is not linked (" << probe_buffer[7] << ")";
  std::size_t before = 0;
  for (int i = 0; i < kFrames; ++i) {
    if (i == kWarmUpFrames) before = allocation_count();
    auto frame = (*sequence)->next();
    ASSERT_TRUE(frame.ok() && frame->has_value());
    Frame f = **frame;
    const auto k = static_cast<std::uint64_t>(i);
    const bool black = k >= kFirstBlack && k < kFirstBlack + kBlackFrames;
    const bool dark = k >= kFirstDark && k < kFirstDark + kDarkFrames;
    for (int y = 0; y < f.image.height; ++y) {
      for (int x = 0; x < f.image.width; ++x) {
        const std::uint8_t v = f.image.row(y)[x];
        pixels[static_cast<std::size_t>(y) * static_cast<std::size_t>(f.image.width) + static_cast<std::size_t>(x)] =
            black ? 0 : static_cast<std::uint8_t>(dark ? v / 2 : v);
      }
    }
    f.image = ImageView{pixels.data(), f.image.width, f.image.height, f.image.width};
    ASSERT_TRUE((*odometry)->process(f, sink).ok());
  }
  const std::size_t allocations = allocation_count() - before;
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(sink.predicted, static_cast<int>(kBlackFrames));
  EXPECT_EQ((*odometry)->stats().reinitialisations, 0u);
  const std::string summary = (*odometry)->summary();
  EXPECT_NE(summary.find(", 5 exposure jump(s) compensated"), std::string::npos) << summary;
}

// A camera that stops (the drone hovers for 40 frames) adds at most the
// one keyframe where it stopped: the keyframe-gap rule waits for motion
// (vo_params::kKeyframeMinMotionDepthRatio), so the window keeps the
// keyframes that carry its baseline. The held frames stay where the camera
// stopped, and the trajectory keeps the profile's accuracy bound.
TEST(VoSynthetic, AHoveringCameraAddsNoKeyframes) {
  constexpr std::uint64_t kHoldAfter = 60;
  constexpr std::uint64_t kHeldFrames = 40;
  constexpr double kHeldDriftSteps = 0.05;  // of the last step before the stop
  constexpr int kFrames = 120;
  auto sequence = synthetic_sequence(MotionProfile::kDrone, kFrames);
  ASSERT_TRUE(sequence.ok());
  HoldSource source(**sequence, kHoldAfter, kHeldFrames);
  auto run = run_vo(source);
  ASSERT_TRUE(run.ok()) << run.error().message;
  const std::vector<PoseEstimate>& e = run->sink.estimates;
  ASSERT_EQ(e.size(), kFrames + kHeldFrames);
  EXPECT_EQ(run->stats.without_pose, 0u) << run->summary;
  const Vec3 stopped_at = e[kHoldAfter].T_world_cam.translation();
  const double step_m = (stopped_at - e[kHoldAfter - 1].T_world_cam.translation()).norm();
  ASSERT_GT(step_m, 0.0);
  int held_keyframes = 0;
  for (std::uint64_t i = kHoldAfter + 1; i <= kHoldAfter + kHeldFrames; ++i) {
    held_keyframes += e[i].keyframe ? 1 : 0;
    EXPECT_LE((e[i].T_world_cam.translation() - stopped_at).norm(), kHeldDriftSteps * step_m) << "frame " << i;
  }
  // One keyframe where the camera stopped (it moved since the last one),
  // none after it; the gap rule alone would add one every 10 frames.
  EXPECT_LE(held_keyframes, 1);
  const Trajectory& inner_gt = (*sequence)->groundtruth();
  Trajectory gt;
  for (std::size_t i = 0; i < e.size(); ++i) gt.push_back({e[i].t_ns, inner_gt[source.inner_index()[i]].T_world_cam});
  auto ate = ate_sim3(run->sink.trajectory(), gt);
  ASSERT_TRUE(ate.ok()) << ate.error().message;
  const double path = path_length_m(inner_gt);
  std::printf("[ synthetic drone, held %llu frames after %llu ] ATE %.5f m  path %.2f m  %s\n",
              static_cast<unsigned long long>(kHeldFrames), static_cast<unsigned long long>(kHoldAfter), ate->rmse_m,
              path, run->summary.c_str());
  EXPECT_LE(ate->rmse_m, kSyntheticAteFractionOfPath * path);
}

// Records which stages' threads started, and on which thread.
class RecordingHook final : public StageThreadHook {
 public:
  void on_stage_start(Stage stage) override {
    const std::lock_guard<std::mutex> lock(mutex_);
    starts_.push_back({stage, std::this_thread::get_id()});
  }
  std::vector<std::pair<Stage, std::thread::id>> starts() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return starts_;
  }

 private:
  mutable std::mutex mutex_;
  std::vector<std::pair<Stage, std::thread::id>> starts_;
};

// The Odometry's own back-end thread goes through the application's hook
// (what `uno run --realtime` gives SCHED_FIFO and a CPU): once, as
// kBackend, on a thread that is not the caller's; below 4 threads there is
// no such thread and no call.
TEST(VoSynthetic, BackEndThreadStartsThroughTheThreadHook) {
  SyntheticConfig sequence_config;
  sequence_config.profile = MotionProfile::kCar;
  sequence_config.frames = 12;
  for (const int threads : {1, 4}) {
    auto sequence = SyntheticSequence::create(sequence_config);
    ASSERT_TRUE(sequence.ok());
    OdometryConfig config;
    config.threads = threads;
    RecordingHook hook;
    auto run = run_vo(**sequence, config, nullptr, &hook);
    ASSERT_TRUE(run.ok()) << run.error().message;
    ASSERT_GT(run->stats.keyframes, 3u) << "the back-end never had a solve to run";
    // The thread called the hook before its first solve, which the run collected.
    const auto starts = hook.starts();
    if (threads == 1) {
      EXPECT_TRUE(starts.empty());
      continue;
    }
    ASSERT_EQ(starts.size(), 1u);
    EXPECT_EQ(starts[0].first, Stage::kBackend);
    EXPECT_NE(starts[0].second, std::this_thread::get_id());
  }
}

// In a short run over the sequence's first frames: the target, set for all
// of them, bounds the first ones too.
void expect_real_accuracy(const std::filesystem::path& dir, double max_ate_m, std::uint64_t max_reinitialisations = 0) {
  auto dataset = open_dataset(dir.string());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  ASSERT_TRUE(dataset->groundtruth.has_value());
  PrefixSource source(*dataset->source, max_test_frames());
  auto run = run_vo(source);
  ASSERT_TRUE(run.ok()) << run.error().message;
  const Trajectory est = run->sink.trajectory();
  EXPECT_EQ(run->stats.without_pose, 0u);
  EXPECT_LE(run->stats.reinitialisations, max_reinitialisations) << run->summary;
  auto ate = ate_sim3(est, *dataset->groundtruth);
  ASSERT_TRUE(ate.ok()) << ate.error().message;
  std::printf("[ %s ] frames %zu  ATE %.5f m  %s\n", dir.filename().c_str(), est.size(), ate->rmse_m,
              run->summary.c_str());
  EXPECT_LE(ate->rmse_m, max_ate_m);
}

// The targets (kitti06 <= 0.05 m, kitti01 <= 1.0 m, dev_car <= 1.0 m,
// dev_drone <= 0.45 mm, dev_handheld <= 0.6 mm, tsukuba <= 0.02 m,
// tartanair <= 0.3 m), tighter where there is room (dev_car).
TEST(VoReal, Kitti06) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti06_0000_0050");
  expect_real_accuracy(seq, 0.05);
}

TEST(VoReal, Kitti01) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti01_0000_0050");
  expect_real_accuracy(seq, 1.0);
}

TEST(VoReal, DevCar) {
  UNO_REQUIRE_SEQUENCE(seq, "dev_car");
  expect_real_accuracy(seq, 0.1);
}

TEST(VoReal, DevDrone) {
  UNO_REQUIRE_SEQUENCE(seq, "dev_drone");
  expect_real_accuracy(seq, 0.00045);
}

// Measured 0.00057 m: the sub-pixel robust losses moved it within
// 0.00057-0.00066 m over their grid (bench/experiments/2026-12-18-accuracy.md), so this target
// has little margin.
TEST(VoReal, DevHandheld) {
  UNO_REQUIRE_SEQUENCE(seq, "dev_handheld");
  expect_real_accuracy(seq, 0.0006);
}

TEST(VoReal, Tsukuba) {
  UNO_REQUIRE_SEQUENCE(seq, "tsukuba_matlab150");
  expect_real_accuracy(seq, 0.02);
}

TEST(VoReal, TartanAir) {
  UNO_REQUIRE_SEQUENCE(seq, "tartanair_P000_189");
  // Tracking is lost once (frame 128 faces a bare wall) and recovers. The
  // re-initialised map's scale is set from the speed before the loss, and
  // the camera slows while lost: the figure swings with how well that last
  // step was estimated (0.22-0.34 m across the robust losses' grid;
  // measured 0.261 m).
  expect_real_accuracy(seq, 0.3, 1);
}

// The drone barely moves (0.16 m of ground-truth jitter): no parallax ever
// reaches the initialisation threshold, and the estimate must not invent
// motion.
TEST(VoReal, EurocStaticDroneStaysPut) {
  UNO_REQUIRE_SEQUENCE(seq, "euroc_v101_first95");
  auto dataset = open_dataset(seq.string());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  PrefixSource source(*dataset->source, max_test_frames());
  auto run = run_vo(source);
  ASSERT_TRUE(run.ok()) << run.error().message;
  EXPECT_EQ(run->stats.without_pose, 0u);
  EXPECT_EQ(path_length_m(run->sink.trajectory()), 0.0) << run->summary;
}

}  // namespace
}  // namespace uno::test
