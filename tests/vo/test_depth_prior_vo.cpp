// The depth prior wired into the odometry: a prior must never make things
// worse, a good one (ground truth under an unknown affine map, plus noise)
// must hold the monocular scale better, and "no prior" must be exactly the
// triangulation-only odometry.
#include <cmath>

#include <gtest/gtest.h>

#include "blackout_source.hpp"
#include "gt_depth_prior.hpp"
#include "io/depth_folder_prior.hpp"
#include "prefix_source.hpp"
#include "support/allocation_counter.hpp"
#include "support/short_run.hpp"
#include "support/test_data.hpp"
#include "uno/no_depth_prior.hpp"
#include "uno/tools/dataset.hpp"
#include "vo/vo_params.hpp"
#include "vo_harness.hpp"

namespace uno::test {
namespace {

// A regression bound, not a gain. Measured with the sub-pixel robust losses
// and the default weight 0.003 (2026-12-18): synthetic car 0.0332 ->
// 0.0308 m, drone 0.00138 -> 0.00142, handheld 0.00052 -> 0.00047; at
// weight 0.01 the drone lost 20 %. TartanAir gains 0.261 -> 0.179 m, mostly
// because the prior carries the scale across its re-initialisation. The ATE
// with a prior may exceed the one without by this factor at most.
constexpr double kNotWorseFactor = 1.15;
// |log scale drift| with the prior may exceed the one without by this much.
constexpr double kDriftTolerance = 0.005;
constexpr double kTartanAirWithPriorMaxAteM = 0.3;

// Sim(3) scale of the second half of the trajectory over that of the first
// half: 1 when the monocular scale holds over the sequence.
double scale_drift(const Trajectory& est, const Trajectory& gt) {
  const PosePairs pairs = associate_by_time(est, gt, 1'000'000);
  const std::size_t half = pairs.size() / 2;
  PosePairs first;
  PosePairs second;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    PosePairs& to = i < half ? first : second;
    to.t_ns.push_back(pairs.t_ns[i]);
    to.est.push_back(pairs.est[i]);
    to.gt.push_back(pairs.gt[i]);
  }
  auto a = compute_ate(first, true);
  auto b = compute_ate(second, true);
  if (!a.ok() || !b.ok()) return std::nan("");
  return b->alignment.scale / a->alignment.scale;
}

struct Outcome {
  double ate_m = -1.0;
  double drift = std::nan("");
  std::string summary;
  std::vector<PoseEstimate> estimates;
};

// depth_prior_one_map with a prior that has one map (ground truth under one
// affine corruption): measured (weight 0.1) ATE car 0.0467 -> 0.0253 m,
// drone 0.0062 -> 0.0051, handheld 0.0052 -> 0.0016; scale drift 1.0003 ->
// 0.9993, 1.0016 -> 1.0012, 1.0198 -> 1.0009. The front-end now drifts far
// less by itself (affine track refinement, sub-pixel robust losses;
// 2026-12-18, weight 0.01): car 0.0332 -> 0.0195 m (drift 1.0026 ->
// 1.0002), handheld 0.00052 -> 0.00044, but drone 0.00138 -> 0.00180: its
// scale drifts 0.02 % without a prior, less than the error of the one map
// fitted at its fourth keyframe (drift 1.0026 with it). Since keyframes
// wait for motion (2026-12-19) the handheld is there too: 0.00033 m and
// drift 1.0003 without a prior, 0.00037 m and 1.0009 with the held map
// (it was 0.00052 -> 0.00044). So the car must gain and the others must
// not lose more than their bound.
constexpr double kOneMapCarAteFactor = 0.7;
constexpr double kOneMapDroneAteFactor = 1.4;
constexpr double kOneMapHandheldAteFactor = 1.2;
constexpr double kOneMapWeight = 0.01;

Outcome run_synthetic(MotionProfile profile, bool with_prior, const OdometryConfig& config = {}) {
  SyntheticConfig sequence_config;
  sequence_config.profile = profile;
  sequence_config.render_depth = true;
  if (short_run()) sequence_config.frames = scenario_frames(default_frame_count(profile));
  auto sequence = SyntheticSequence::create(sequence_config);
  EXPECT_TRUE(sequence.ok());
  if (!sequence.ok()) return {};
  GtDepthPrior prior(**sequence, AffineCorruption{});
  auto run = run_vo(**sequence, config, with_prior ? &prior : nullptr);
  EXPECT_TRUE(run.ok()) << run.error().message;
  if (!run.ok()) return {};
  if (with_prior) {
    EXPECT_GT(prior.loads(), 2) << "the prior was never asked";
  }
  Outcome outcome;
  const Trajectory est = run->sink.trajectory();
  auto ate = ate_sim3(est, (*sequence)->groundtruth());
  if (ate.ok()) outcome.ate_m = ate->rmse_m;
  outcome.drift = scale_drift(est, (*sequence)->groundtruth());
  outcome.summary = run->summary;
  outcome.estimates = run->sink.estimates;
  return outcome;
}

// Per-keyframe maps (the default) must not make things worse; the prior's
// one map, held (depth_prior_one_map), must carry the initial scale: the
// ATE falls and the scale drift does not grow. Without a prior both
// configurations are the same odometry, so one run serves as the reference.
void expect_prior_helps(MotionProfile profile, double one_map_ate_factor) {
  const Outcome without = run_synthetic(profile, false);
  const Outcome with = run_synthetic(profile, true);
  OdometryConfig one_map;
  one_map.depth_prior_one_map = true;
  one_map.depth_prior_weight = kOneMapWeight;
  const Outcome held = run_synthetic(profile, true, one_map);
  std::printf("[ synthetic %s ] ATE without prior %.5f m, with prior %.5f m, with one held map %.5f m; "
              "scale drift %.4f -> %.4f, %.4f  (%s)\n",
              to_string(profile), without.ate_m, with.ate_m, held.ate_m, without.drift, with.drift, held.drift,
              with.summary.c_str());
  ASSERT_GT(without.ate_m, 0.0);
  ASSERT_GT(with.ate_m, 0.0);
  ASSERT_GT(held.ate_m, 0.0);
  EXPECT_NE(with.summary.find("depth prior fitted on"), std::string::npos) << with.summary;
  EXPECT_EQ(with.summary.find("depth prior fitted on 0 "), std::string::npos) << with.summary;
  if (!judged_in_full("the prior's effect on the ATE and the scale drift")) return;
  EXPECT_LE(with.ate_m, kNotWorseFactor * without.ate_m) << to_string(profile);
  EXPECT_LE(std::abs(std::log(with.drift)), std::abs(std::log(without.drift)) + kDriftTolerance) << to_string(profile);
  EXPECT_LE(held.ate_m, one_map_ate_factor * without.ate_m) << to_string(profile);
  EXPECT_LE(std::abs(std::log(held.drift)), std::abs(std::log(without.drift)) + kDriftTolerance) << to_string(profile);
}

TEST(VoDepthPrior, GroundTruthUnderAffineMapCar) { expect_prior_helps(MotionProfile::kCar, kOneMapCarAteFactor); }
TEST(VoDepthPrior, GroundTruthUnderAffineMapDrone) { expect_prior_helps(MotionProfile::kDrone, kOneMapDroneAteFactor); }
TEST(VoDepthPrior, GroundTruthUnderAffineMapHandheld) { expect_prior_helps(MotionProfile::kHandheld, kOneMapHandheldAteFactor); }

// Estimated over true distance covered by the frames [from, to) of a run
// through a BlackoutSource: the map's local scale there.
double local_scale(const std::vector<PoseEstimate>& estimates, const BlackoutSource& source, const Trajectory& gt,
                   std::uint64_t from, std::uint64_t to) {
  double est_m = 0.0;
  double gt_m = 0.0;
  for (std::uint64_t i = from + 1; i < to; ++i) {
    est_m += (estimates[i].T_world_cam.translation() - estimates[i - 1].T_world_cam.translation()).norm();
    const std::uint64_t a = source.inner_index()[i - 1];
    const std::uint64_t b = source.inner_index()[i];
    gt_m += (gt[b].T_world_cam.translation() - gt[a].T_world_cam.translation()).norm();
  }
  return est_m / gt_m;
}

// Tracking is lost on a blank stretch (longer than the odometry bridges)
// and the camera comes back at twice
// its speed. Without a prior the new map's scale is set from the old speed
// and comes out about half the old one; the prior, read through the last
// keyframe's affine map, must carry the old scale across.
TEST(VoDepthPrior, CarriesTheScaleAcrossAReinitialisation) {
  constexpr std::uint64_t kFirstBlank = 30;
  constexpr std::uint64_t kBlankFrames = vo_params::kMaxPredictedFrames + 1;
  constexpr int kStrideAfter = 2;
  constexpr std::uint64_t kSettleFrames = 8;  // the re-initialisation and the first keyframes after it
  constexpr std::uint64_t kSpanFrames = 10;
  SyntheticConfig sequence_config;
  sequence_config.profile = MotionProfile::kCar;
  sequence_config.render_depth = true;
  double ratio[2] = {0.0, 0.0};
  for (const int with_prior : {0, 1}) {
    auto sequence = SyntheticSequence::create(sequence_config);
    ASSERT_TRUE(sequence.ok());
    BlackoutSource source(**sequence, kFirstBlank, kBlankFrames, kStrideAfter);
    GtDepthPrior prior(**sequence, AffineCorruption{});
    auto run = run_vo(source, {}, with_prior == 1 ? &prior : nullptr);
    ASSERT_TRUE(run.ok()) << run.error().message;
    EXPECT_EQ(run->stats.reinitialisations, 1u) << run->summary;
    EXPECT_EQ(run->stats.without_pose, 0u) << run->summary;
    const std::uint64_t after = kFirstBlank + kBlankFrames + kSettleFrames;
    ASSERT_GE(run->sink.estimates.size(), after + kSpanFrames);
    const Trajectory& gt = (*sequence)->groundtruth();
    const double before = local_scale(run->sink.estimates, source, gt, kFirstBlank - kSpanFrames, kFirstBlank);
    ratio[with_prior] = local_scale(run->sink.estimates, source, gt, after, after + kSpanFrames) / before;
    std::printf("[ synthetic car, lost for %llu frames, back at %dx speed ] %s prior: scale after / before %.3f  (%s)\n",
                static_cast<unsigned long long>(kBlankFrames), kStrideAfter, with_prior == 1 ? "with" : "without",
                ratio[with_prior], run->summary.c_str());
  }
  EXPECT_LT(ratio[0], 0.7) << "without a prior the speed sets the scale: it should come out near 1 / stride";
  EXPECT_NEAR(ratio[1], 1.0, 0.05);
}

// A prior that never answers changes no bit: the window gets no prior
// residual and no affine unknown.
TEST(VoDepthPrior, PriorWithoutSamplesIsTheTriangulationOnlyOdometry) {
  SyntheticConfig config;
  config.profile = MotionProfile::kDrone;
  config.frames = 60;
  std::vector<PoseEstimate> runs[2];
  for (int attempt = 0; attempt < 2; ++attempt) {
    auto sequence = SyntheticSequence::create(config);
    ASSERT_TRUE(sequence.ok());
    NoDepthPrior none;
    auto run = run_vo(**sequence, OdometryConfig{}, attempt == 0 ? nullptr : &none);
    ASSERT_TRUE(run.ok()) << run.error().message;
    runs[attempt] = run->sink.estimates;
  }
  ASSERT_EQ(runs[0].size(), runs[1].size());
  for (std::size_t i = 0; i < runs[0].size(); ++i) {
    ASSERT_EQ(runs[0][i].T_world_cam.matrix(), runs[1][i].T_world_cam.matrix()) << "frame " << i;
  }
}

TEST(VoDepthPrior, TartanAirWithGroundTruthDepthFolder) {
  UNO_REQUIRE_SEQUENCE(dir, "tartanair_P000_189");
  if (!std::filesystem::is_directory(dir / "depth")) GTEST_SKIP() << dir << " has no depth/ folder; skipping";
  double ate[2] = {-1.0, -1.0};
  for (int with_prior = 0; with_prior < 2; ++with_prior) {
    auto dataset = open_dataset(dir.string());
    ASSERT_TRUE(dataset.ok()) << dataset.error().message;
    auto prior = io::DepthFolderPrior::open(dir / "depth", dataset->source->camera().width(),
                                            dataset->source->camera().height(), dataset->source->frame_count());
    ASSERT_TRUE(prior.ok()) << prior.error().message;
    PrefixSource source(*dataset->source, max_test_frames());
    auto run = run_vo(source, OdometryConfig{}, with_prior == 1 ? prior->get() : nullptr);
    ASSERT_TRUE(run.ok()) << run.error().message;
    auto result = ate_sim3(run->sink.trajectory(), *dataset->groundtruth);
    ASSERT_TRUE(result.ok()) << result.error().message;
    ate[with_prior] = result->rmse_m;
    std::printf("[ tartanair ] %s prior: ATE %.4f m  %s\n", with_prior == 1 ? "with" : "without", ate[with_prior],
                run->summary.c_str());
  }
  if (judged_in_full("the prior's effect on the ATE")) {
    EXPECT_LE(ate[1], kNotWorseFactor * ate[0]);
  }
  // The target: 0.271 m measured (2026-12-18) against 0.353 m without;
  // the prior carries the scale across the one re-initialisation.
  EXPECT_LE(ate[1], kTartanAirWithPriorMaxAteM);
}

}  // namespace
}  // namespace uno::test

namespace uno::test {
namespace {

// Counts poses without storing them: a sink that never allocates.
class CountingSink final : public PoseSink {
 public:
  Status write(const PoseEstimate& e) override {
    if (e.has_pose()) ++poses;
    return ok_status();
  }
  Status flush() override { return ok_status(); }
  int poses = 0;
};

// The prior path (load, sampling, affine fit, prior residuals) allocates
// nothing once the odometry is warm, as the rest of a frame does not.
TEST(VoDepthPrior, KeyframesWithAPriorAllocateNothing) {
  SyntheticConfig config;
  config.profile = MotionProfile::kDrone;
  config.frames = 80;
  config.render_depth = true;
  auto sequence = SyntheticSequence::create(config);
  ASSERT_TRUE(sequence.ok());
  GtDepthPrior prior(**sequence, AffineCorruption{});
  auto odometry = Odometry::create((*sequence)->camera(), OdometryConfig{}, &prior);
  ASSERT_TRUE(odometry.ok());
  CountingSink sink;
  const std::size_t probe = allocation_count();
  const std::vector<int> probe_buffer(64, 1);
  ASSERT_GT(allocation_count(), probe) << "the allocation counter is not linked (" << probe_buffer[7] << ")";
  constexpr int kWarmUpFrames = 40;
  std::size_t before = 0;
  int loads_before = 0;
  for (int i = 0; i < config.frames; ++i) {
    if (i == kWarmUpFrames) {
      before = allocation_count();
      loads_before = prior.loads();
    }
    auto frame = (*sequence)->next();
    ASSERT_TRUE(frame.ok() && frame->has_value());
    ASSERT_TRUE((*odometry)->process(**frame, sink).ok());
  }
  const std::size_t allocations = allocation_count() - before;
  EXPECT_GT(prior.loads(), loads_before) << "no keyframe after the warm-up: the test checks nothing";
  EXPECT_EQ(allocations, 0u) << sink.poses << " poses";
}

}  // namespace
}  // namespace uno::test
