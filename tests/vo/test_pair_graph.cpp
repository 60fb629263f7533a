// The window's pair graph (OdometryConfig::graph): which pairs the chain,
// dense and gumbel policies select, the relative-pose edge a kept pair gets
// from its expert (information, gate, and how it pulls the window), and the
// odometry with the graph on: edges are added, nothing allocates per frame,
// the bits do not depend on the thread count, a keep-all scorer is dense and
// a drop-all one is chain.
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "backend/bundle_adjuster.hpp"
#include "support/allocation_counter.hpp"
#include "support/oracle_expert.hpp"
#include "uno/tools/synthetic.hpp"
#include "visual_odometry_run.hpp"
#include "vo/pair_edges.hpp"
#include "vo/pair_selection.hpp"
#include "vo/visual_odometry.hpp"
#include "vo_harness.hpp"

namespace uno::test {
namespace {

constexpr int kTracks = 8;
constexpr double kRadPerDeg = std::numbers::pi / 180.0;

// A window of n keyframes (frame indices 10, 20, ...) that all saw tracks 0..7.
std::unique_ptr<KeyframeWindow> make_window(int n, const std::vector<SE3>& T_world_cam = {}) {
  auto window = std::make_unique<KeyframeWindow>();
  window->configure(kTracks, false);
  std::vector<std::uint32_t> ids(kTracks);
  std::vector<Vec2> xy(kTracks);
  for (int t = 0; t < kTracks; ++t) {
    ids[static_cast<std::size_t>(t)] = static_cast<std::uint32_t>(t);
    xy[static_cast<std::size_t>(t)] = Vec2(0.01 * t, -0.02 * t);
  }
  for (int k = 0; k < n; ++k) {
    WindowKeyframe record;
    record.frame_index = static_cast<std::uint64_t>(10 * (k + 1));
    if (!T_world_cam.empty()) record.T_world_cam = T_world_cam[static_cast<std::size_t>(k)];
    for (Vec2& p : xy) p.x() += 0.001;  // each keyframe sees them a little moved
    window->push(record, ids, xy);
  }
  return window;
}

// Keeps the pairs at most two slots apart (a known answer).
class NearScorer final : public PairScorer {
 public:
  float keep_logit(const WindowPair& pair) override {
    ++calls;
    EXPECT_EQ(pair.frame_i, static_cast<std::uint64_t>(10 * (pair.slot_i + 1)));
    EXPECT_EQ(pair.frame_j, static_cast<std::uint64_t>(10 * (pair.slot_j + 1)));
    return pair.slot_j - pair.slot_i <= 2 ? 1.0f : -1.0f;
  }
  int calls = 0;
};

class ConstantScorer final : public PairScorer {
 public:
  explicit ConstantScorer(float logit) : logit_(logit) {}
  float keep_logit(const WindowPair&) override { return logit_; }

 private:
  float logit_;
};

PairSelectionInput policy(GraphPolicy graph, PairScorer* scorer = nullptr, int samples = 1, std::uint64_t seed = 0) {
  PairSelectionInput input;
  input.policy = graph;
  input.scorer = scorer;
  input.samples = samples;
  input.seed = seed;
  return input;
}

TEST(PairSelection, ChainSelectsNoPair) {
  const auto window = make_window(kWindowKeyframes);
  NearScorer scorer;
  EXPECT_EQ(select_pairs(*window, policy(GraphPolicy::kChain, &scorer)).count, 0);
  EXPECT_EQ(scorer.calls, 0);
}

TEST(PairSelection, DenseSelectsEveryPairOldestFirstWithinTheEdgeCapacity) {
  for (int n = 1; n <= kWindowKeyframes; ++n) {
    const auto window = make_window(n);
    const PairSelection s = select_pairs(*window, policy(GraphPolicy::kDense));
    ASSERT_EQ(s.count, n * (n - 1) / 2) << n;
    int p = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j, ++p) {
        EXPECT_EQ(s.pairs[static_cast<std::size_t>(p)].slot_i, i);
        EXPECT_EQ(s.pairs[static_cast<std::size_t>(p)].slot_j, j);
      }
    }
  }
  EXPECT_EQ(kMaxWindowPairs, 21);  // K = 6 keyframes and the newest: K (K + 1) / 2
  EXPECT_LE(kMaxWindowPairs, kMaxRelativePoseEdges);
}

TEST(PairSelection, GumbelKeepsWhatTheScorerKeeps) {
  const auto window = make_window(kWindowKeyframes);
  NearScorer scorer;
  const PairSelection s = select_pairs(*window, policy(GraphPolicy::kGumbel, &scorer));
  EXPECT_EQ(scorer.calls, kMaxWindowPairs);
  ASSERT_EQ(s.count, (kWindowKeyframes - 1) + (kWindowKeyframes - 2));
  for (int p = 0; p < s.count; ++p)
    EXPECT_LE(s.pairs[static_cast<std::size_t>(p)].slot_j - s.pairs[static_cast<std::size_t>(p)].slot_i, 2);
  // Many samples of a clear logit vote the same way.
  const PairSelection voted = select_pairs(*window, policy(GraphPolicy::kGumbel, &scorer, 51, 7));
  ASSERT_EQ(voted.count, s.count);
}

TEST(PairSelection, GumbelDropsWithoutAScorerOrALogit) {
  const auto window = make_window(kWindowKeyframes);
  EXPECT_EQ(select_pairs(*window, policy(GraphPolicy::kGumbel)).count, 0);
  ConstantScorer nan_scorer(std::numeric_limits<float>::quiet_NaN());
  EXPECT_EQ(select_pairs(*window, policy(GraphPolicy::kGumbel, &nan_scorer)).count, 0);
  EXPECT_EQ(select_pairs(*window, policy(GraphPolicy::kGumbel, &nan_scorer, 5, 1)).count, 0);
}

// At logit 0 every pair is a coin flip: the seed decides, the same seed the same way.
TEST(PairSelection, GraphSamplesAreSeededAndDeterministic) {
  const auto window = make_window(kWindowKeyframes);
  ConstantScorer coin(0.0f);
  auto mask = [&](std::uint64_t seed) {
    const PairSelection s = select_pairs(*window, policy(GraphPolicy::kGumbel, &coin, 5, seed));
    std::uint64_t bits = 0;  // one bit per (i, j): up to 7 x 7 of them
    for (int p = 0; p < s.count; ++p) {
      const WindowPair& pair = s.pairs[static_cast<std::size_t>(p)];
      bits |= std::uint64_t{1} << (pair.slot_i * kWindowKeyframes + pair.slot_j);
    }
    return bits;
  };
  int differing = 0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    EXPECT_EQ(mask(seed), mask(seed));
    if (mask(seed) != mask(seed + 100)) ++differing;
  }
  EXPECT_GE(differing, 4);
  EXPECT_EQ(select_pairs(*window, policy(GraphPolicy::kGumbel, &coin, 1, 3)).count,
            0);  // the noise-free limit: 0 drops
}

// An expert that gives one fixed answer and records what it was asked.
class FixedExpert final : public PoseExpert {
 public:
  explicit FixedExpert(const PoseHypothesis& answer) : answer_(answer) {}
  Status configure(const ExpertConfig&) override { return ok_status(); }
  PoseHypothesis propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) override {
    asked_points = static_cast<int>(edge.xy_ref.size());
    if (!edge.xy_ref.empty()) first_ref = edge.xy_ref[0], first_cur = edge.xy_cur[0];
    std::fill(inlier_mask.begin(), inlier_mask.end(), 1);
    return answer_;
  }
  PoseHypothesis answer_;
  int asked_points = 0;
  Vec2 first_ref = Vec2::Zero();
  Vec2 first_cur = Vec2::Zero();
};

PoseHypothesis answer_of(const SE3& T_j_i, int inliers, double parallax_deg) {
  PoseHypothesis h;
  h.status = ExpertStatus::kPose;
  h.model = RelativePoseModel::kEssential;
  h.R_cur_ref = T_j_i.rotation();
  h.t_cur_ref = T_j_i.translation().normalized();
  h.points = h.inliers = inliers;
  h.median_parallax_deg = parallax_deg;
  h.confidence = 1.0;
  return h;
}

TEST(PairEdges, InformationIsTheRotationFromInliersAndTheTranslationAcrossItsDirection) {
  const SE3 T_j_i(Mat3(Eigen::AngleAxisd(0.1, Vec3::UnitY())), Vec3(0.6, 0.0, 0.8));
  PoseHypothesis h = answer_of(T_j_i, 100, 2.0);
  const double norm_m = 0.5;
  const Mat6 info = pair_edge_information(h, norm_m);
  EXPECT_LE((info.bottomRightCorner<3, 3>() - 100.0 * Mat3::Identity()).norm(), 1e-12);
  const Mat3 coupling = info.topRightCorner<3, 3>();
  EXPECT_EQ(coupling.norm(), 0.0);
  const Vec3 u(0.6, 0.0, 0.8);
  EXPECT_LE((info.topLeftCorner<3, 3>() * u).norm(), 1e-9);  // the scale, along u, is left free
  const double across = 100.0 * std::pow(2.0 * kRadPerDeg, 2) / (norm_m * norm_m);
  EXPECT_NEAR(Vec3::UnitY().dot(info.topLeftCorner<3, 3>() * Vec3::UnitY()), across, 1e-9);
  h.status = ExpertStatus::kRotationOnly;
  h.t_cur_ref = Vec3::Zero();
  const Mat3 rotation_only = pair_edge_information(h, norm_m).topLeftCorner<3, 3>();
  EXPECT_EQ(rotation_only.norm(), 0.0);
  h.status = ExpertStatus::kTooFewInliers;
  EXPECT_EQ(pair_edge_information(h, norm_m).norm(), 0.0);
}

std::unique_ptr<BundleProblem> problem_of(const std::vector<SE3>& T_world_cam) {
  auto problem = std::make_unique<BundleProblem>();
  for (const SE3& T : T_world_cam) EXPECT_TRUE(problem->add_keyframe({.T_cam_world = T.inverse()}).ok());
  return problem;
}

// Keyframes 0 and 1 held at the truth, keyframe 2 off by 1 deg and 5 cm:
// the edges (0, 2) and (1, 2), true rotations and directions, turn it back
// and place its centre where the two directions meet, though neither edge
// has a scale.
TEST(PairEdges, TwoDirectionEdgesPullTheWindowOntoTheTruth) {
  const std::vector<SE3> truth{SE3(), SE3(Mat3::Identity(), Vec3(0.3, 0.0, 0.0)),
                               SE3(Mat3(Eigen::AngleAxisd(0.05, Vec3::UnitY())), Vec3(0.4, 0.05, 0.5))};
  std::vector<SE3> start = truth;
  start[2] = SE3(Mat3(Eigen::AngleAxisd(kRadPerDeg, Vec3(1, 1, 0).normalized())), Vec3(0.03, -0.02, 0.03)) * truth[2];
  const auto window = make_window(3, start);
  auto problem = problem_of(start);
  problem->keyframe(1).pose_fixed = true;
  problem->set_scale_gauge({.keyframe_a = -1});
  PairEdges edges;
  edges.configure(PairEdgeOptions{.pixel_sigma_norm = 0.002, .weight = 1.0, .gate_chi2 = 1e12}, kTracks);
  for (const int i : {0, 1}) {
    const SE3 T_j_i = truth[2].inverse() * truth[static_cast<std::size_t>(i)];
    FixedExpert expert(answer_of(T_j_i, 200, 5.0));
    const WindowPair pair{i, 2, window->record(i).frame_index, window->record(2).frame_index};
    RelativePoseEdge edge;
    ASSERT_EQ(edges.build(*window, *problem, pair, expert, {1, nullptr}, &edge), PairEdgeOutcome::kEdge);
    EXPECT_EQ(expert.asked_points, kTracks);  // every shared track, as i's and 2's bearings
    EXPECT_EQ(expert.first_ref, window->xy_norm(i)[0]);
    EXPECT_EQ(expert.first_cur, window->xy_norm(2)[0]);
    // The measured translation keeps the window's current norm.
    const SE3 now = start[2].inverse() * start[static_cast<std::size_t>(i)];
    EXPECT_NEAR(edge.T_j_i.translation().norm(), now.translation().norm(), 1e-12);
    ASSERT_TRUE(problem->add_relative_pose_edge(edge).ok());
  }
  BundleAdjusterOptions options;
  options.max_iterations = 30;
  const BundleReport report = BundleAdjuster(options).solve(*problem);
  ASSERT_TRUE(report.ok) << report.reason;
  const SE3 T_world_2 = problem->keyframe(2).T_cam_world.inverse();
  EXPECT_LT((T_world_2.translation() - truth[2].translation()).norm(), 1e-6);
  EXPECT_LT(so3_log(T_world_2.rotation().transpose() * truth[2].rotation()).norm(), 1e-8);
}

TEST(PairEdges, AnAnswerFarFromTheWindowIsGatedAndAFailureGivesNoEdge) {
  const std::vector<SE3> truth{SE3(), SE3(Mat3::Identity(), Vec3(0.3, 0.0, 0.0))};
  const auto window = make_window(2, truth);
  auto problem = problem_of(truth);
  PairEdges edges;
  edges.configure(PairEdgeOptions{}, kTracks);
  const SE3 T_1_0 = truth[1].inverse() * truth[0];
  const WindowPair pair{0, 1, 10, 20};
  RelativePoseEdge edge;
  FixedExpert agreeing(answer_of(T_1_0, 200, 3.0));
  EXPECT_EQ(edges.build(*window, *problem, pair, agreeing, {1, nullptr}, &edge), PairEdgeOutcome::kEdge);
  EXPECT_NEAR(edge.information(5, 5), PairEdgeOptions{}.weight * 200.0, 1e-9);
  // 0.5 deg is ~25 sigma of a rotation from 200 inliers at 1 px / 500 px.
  const SE3 turned(Mat3(Eigen::AngleAxisd(0.5 * kRadPerDeg, Vec3::UnitX())), Vec3::Zero());
  FixedExpert off(answer_of(turned * T_1_0, 200, 3.0));
  EXPECT_EQ(edges.build(*window, *problem, pair, off, {1, nullptr}, &edge), PairEdgeOutcome::kGated);
  PoseHypothesis failed;
  failed.status = ExpertStatus::kTooFewInliers;
  FixedExpert failing(failed);
  EXPECT_EQ(edges.build(*window, *problem, pair, failing, {1, nullptr}, &edge), PairEdgeOutcome::kNoAnswer);
}

// ---- the odometry with the graph on ----

OdometryConfig graph_config(GraphPolicy graph, int threads = 1) {
  OdometryConfig config;
  config.graph = graph;
  config.threads = threads;
  return config;
}

// VisualOdometry with a scorer (the facade has none yet).
VoRun run_with_scorer(SyntheticSequence& sequence, const OdometryConfig& config, PairScorer* scorer) {
  VoRun run;
  VisualOdometry vo(sequence.camera(), nullptr, nullptr, scorer);
  run_visual_odometry(vo, sequence, config, &run);
  return run;
}

void expect_same_bits(const VoRun& a, const VoRun& b, const char* what) {
  ASSERT_EQ(a.sink.estimates.size(), b.sink.estimates.size()) << what;
  for (std::size_t i = 0; i < a.sink.estimates.size(); ++i) {
    EXPECT_EQ(a.sink.estimates[i].state, b.sink.estimates[i].state) << what << " frame " << i;
    EXPECT_EQ(a.sink.estimates[i].T_world_cam.matrix(), b.sink.estimates[i].T_world_cam.matrix())
        << what << " frame " << i;
  }
}

// "graph dense: E edge(s) of ..." -> E.
int edges_in(const std::string& summary) {
  const std::size_t at = summary.find("graph dense: ");
  if (at == std::string::npos) return -1;
  return std::atoi(summary.c_str() + at + 13);
}

TEST(VoPairGraph, DenseAddsEdgesAndGivesTheSameBitsAtEveryThreadCount) {
  constexpr int kFrames = 24;
  std::vector<VoRun> runs;
  for (const int threads : {1, 4}) {
    auto sequence = sequence_of(MotionProfile::kCar, kFrames);
    ASSERT_TRUE(sequence);
    auto run = run_vo(*sequence, graph_config(GraphPolicy::kDense, threads));
    ASSERT_TRUE(run.ok()) << run.error().message;
    EXPECT_GT(edges_in(run->summary), 0) << run->summary;
    runs.push_back(std::move(*run));
  }
  expect_same_bits(runs[0], runs[1], "threads 1 vs 4");
}

TEST(VoPairGraph, DenseAllocatesNothingPerFrame) {
  constexpr int kFrames = 50;
  constexpr int kWarmUpFrames = 25;
  auto sequence = sequence_of(MotionProfile::kDrone, kFrames);
  ASSERT_TRUE(sequence);
  auto odometry = Odometry::create(sequence->camera(), graph_config(GraphPolicy::kDense));
  ASSERT_TRUE(odometry.ok());
  RecordingSink sink;
  sink.estimates.reserve(kFrames);
  std::size_t before = 0;
  std::uint64_t keyframes_before = 0;
  for (int i = 0; i < kFrames; ++i) {
    if (i == kWarmUpFrames) {
      before = allocation_count();
      keyframes_before = (*odometry)->stats().keyframes;
    }
    auto frame = sequence->next();
    ASSERT_TRUE(frame.ok() && frame->has_value());
    ASSERT_TRUE((*odometry)->process(**frame, sink).ok());
  }
  const std::size_t allocations = allocation_count() - before;
  EXPECT_GT((*odometry)->stats().keyframes, keyframes_before + 3) << "too few keyframes: the test checks little";
  EXPECT_EQ(allocations, 0u);
  EXPECT_GT(edges_in((*odometry)->summary()), 0) << (*odometry)->summary();
}

TEST(VoPairGraph, GumbelWithAKeepAllScorerIsDenseAndWithADropAllOneIsChain) {
  constexpr int kFrames = 30;
  auto run = [&](GraphPolicy graph, PairScorer* scorer) {
    auto sequence = sequence_of(MotionProfile::kDrone, kFrames);
    return run_with_scorer(*sequence, graph_config(graph), scorer);
  };
  ConstantScorer keep(2.0f);
  ConstantScorer drop(-2.0f);
  expect_same_bits(run(GraphPolicy::kGumbel, &keep), run(GraphPolicy::kDense, nullptr), "keep-all vs dense");
  const VoRun chain = run(GraphPolicy::kChain, nullptr);
  expect_same_bits(run(GraphPolicy::kGumbel, &drop), chain, "drop-all vs chain");
  EXPECT_EQ(chain.summary.find(", graph "), std::string::npos) << "chain says nothing of a graph: " << chain.summary;
}

TEST(VoPairGraph, GumbelWithoutAScorerIsAConfigurationError) {
  auto sequence = sequence_of(MotionProfile::kDrone, 2);
  ASSERT_TRUE(sequence);
  auto odometry = Odometry::create(sequence->camera(), graph_config(GraphPolicy::kGumbel));
  ASSERT_FALSE(odometry.ok());
  EXPECT_EQ(odometry.error().code, ErrorCode::kUsage);
  EXPECT_NE(odometry.error().message.find("gumbel"), std::string::npos);
}

// The edges from the true relative poses (the oracle expert) move the
// window towards the truth: dense is closer than chain (the plumbing is
// right; whether an expert's edges help is the expert's accuracy).
TEST(VoPairGraph, TrueEdgesPullTheWindowTowardsTheTruth) {
  constexpr int kFrames = 50;
  double ate_m[2] = {0, 0};
  for (const GraphPolicy graph : {GraphPolicy::kChain, GraphPolicy::kDense}) {
    auto sequence = sequence_of(MotionProfile::kDrone, kFrames);
    ASSERT_TRUE(sequence);
    OracleExpert oracle(sequence->groundtruth(), OracleBehaviour{});
    VoRun run;
    VisualOdometry vo(sequence->camera(), nullptr, &oracle);
    ASSERT_NO_FATAL_FAILURE(run_visual_odometry(vo, *sequence, graph_config(graph), &run));
    auto ate = ate_sim3(run.sink.trajectory(), sequence->groundtruth());
    ASSERT_TRUE(ate.ok());
    ate_m[graph == GraphPolicy::kDense] = ate->rmse_m;
    std::printf("[ drone, oracle expert, %s ] ATE %.6f m  %s\n", to_string(graph), ate->rmse_m, vo.summary().c_str());
  }
  EXPECT_LT(ate_m[1], 0.75 * ate_m[0]);
}

}  // namespace
}  // namespace uno::test
