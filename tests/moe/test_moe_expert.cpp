// The MoE pose expert on a constructed model (nn/constant_network.hpp: every
// weight 0, biases chosen): a gate forced to expert k gives expert k's
// known pose where the tracks agree with it, the geometric answer where
// they do not (a fallback) or where the gate picks expert 0, and
// --learned-experts N keeps the gate to the first N. Also the expert-usage
// bins and the embedding of a model generated at build time.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "geometry/geometric_expert.hpp"
#include "moe/frame_encodings.hpp"
#include "moe/moe_expert.hpp"
#include "support/constructed_model.hpp"
#include "uno/model.hpp"

namespace uno::embedded {
std::span<const std::uint8_t> test_model();  // generated at build time (tests/moe/CMakeLists.txt)
}  // namespace uno::embedded

namespace uno::moe {
namespace {

constexpr int kW = 640;
constexpr int kH = 480;
constexpr double kFocalPx = 500.0;

struct Fixture {
  explicit Fixture(nn::test::ConstructedModelOptions o, ExpertMode mode = ExpertMode::kMoe, int learned = 0) {
    bytes = nn::test::ConstructedModel(o).bytes();
    EXPECT_TRUE(nn::load_model_bundle(bytes, bundle).ok());
    EXPECT_TRUE(encodings.configure(bundle, kW, kH).ok());
    std::vector<std::uint8_t> px(kW * kH);
    for (std::size_t i = 0; i < px.size(); ++i) px[i] = static_cast<std::uint8_t>(i * 7 % 251);
    const ImageView frame{px.data(), kW, kH, kW};
    EXPECT_TRUE(encodings.encode(0, frame).ok());
    EXPECT_TRUE(encodings.encode(1, frame).ok());
    pair = {&encodings.previous(), &encodings.current()};
    EXPECT_TRUE(expert.configure_model(bundle, encodings.features_desc(), {mode, learned, kFocalPx}).ok());
    ExpertConfig c;
    c.max_points = 200;
    c.inlier_threshold_norm = 1.0 / kFocalPx;
    EXPECT_TRUE(expert.configure(c).ok());
  }
  std::vector<std::uint8_t> bytes;
  nn::ModelBundle bundle;
  FrameEncodings encodings;
  PairEncodings pair;
  MoeExpert expert;
};

// Expert k's pose as the constructed weights give it (float dequantisation).
void constructed_pose(int k, Mat3& R_cur_ref, Vec3& t_cur_ref) {
  nn::LearnedPose p;
  p.rotation_rad = {0.0, nn::networks::pose_rotation_rad(static_cast<double>(10 * k * 0.1f)), 0.0};
  p.translation_unit = {0.0, 0.0, 1.0};
  learned_to_cur_ref(p, R_cur_ref, t_cur_ref);
}

struct Edge {
  std::vector<Vec2> xy_ref, xy_cur;
  std::vector<std::uint8_t> mask;
};

Edge make_edge(const Mat3& R_cur_ref, const Vec3& t_cur_ref, int points) {
  Prng prng(5);
  Edge e;
  while (static_cast<int>(e.xy_ref.size()) < points) {
    const Vec3 p_ref(prng.uniform_in(-1.5, 1.5), prng.uniform_in(-1.0, 1.0), prng.uniform_in(3.0, 8.0));
    const Vec3 p_cur = R_cur_ref * p_ref + t_cur_ref;
    e.xy_ref.push_back(p_ref.hnormalized());
    e.xy_cur.push_back(p_cur.hnormalized());
  }
  e.mask.assign(static_cast<std::size_t>(points), 0);
  return e;
}

ExpertInput input_of(const Edge& e, const PairEncodings* pair) {
  ExpertInput in;
  in.xy_ref = e.xy_ref;
  in.xy_cur = e.xy_cur;
  in.seed = 3;
  in.features = pair;
  return in;
}

TEST(MoeExpert, GateForcedToALearnedExpertGivesItsPoseWhereTheTracksAgree) {
  Fixture f({.learned_experts = 3, .forced_expert = 2});
  Mat3 R;
  Vec3 t;
  constructed_pose(2, R, t);
  Edge e = make_edge(R, 0.4 * t, 150);
  const PoseHypothesis h = f.expert.propose(input_of(e, &f.pair), e.mask);
  EXPECT_EQ(f.expert.last().chosen, 2);
  EXPECT_FALSE(f.expert.last().fallback);
  ASSERT_EQ(h.status, ExpertStatus::kPose);
  EXPECT_STREQ(h.reason, "learned expert");
  EXPECT_LT((h.R_cur_ref - R).norm(), 1e-12);
  EXPECT_LT((h.t_cur_ref - t).norm(), 1e-12);
  EXPECT_NEAR(*h.scale, std::exp(nn::networks::pose_log_scale(static_cast<double>(0.1f))), 1e-12);
  EXPECT_EQ(h.inliers, 150);
}

TEST(MoeExpert, TracksThatContradictTheLearnedPoseKeepTheGeometricAnswer) {
  Fixture f({.learned_experts = 3, .forced_expert = 1});
  const Mat3 R = so3_exp(Vec3(0.0, -0.05, 0.02));
  const Vec3 t = Vec3(1.0, 0.0, 0.2).normalized();
  Edge e = make_edge(R, 0.4 * t, 150);
  const PoseHypothesis h = f.expert.propose(input_of(e, &f.pair), e.mask);
  GeometricExpert geometric;
  ExpertConfig c;
  c.max_points = 200;
  c.inlier_threshold_norm = 1.0 / kFocalPx;
  ASSERT_TRUE(geometric.configure(c).ok());
  std::vector<std::uint8_t> mask(150);
  const PoseHypothesis g = geometric.propose(input_of(e, nullptr), mask);
  EXPECT_EQ(f.expert.last().chosen, 1);
  EXPECT_TRUE(f.expert.last().fallback);
  EXPECT_EQ(h.status, g.status);
  EXPECT_EQ(h.R_cur_ref, g.R_cur_ref);
  EXPECT_EQ(h.t_cur_ref, g.t_cur_ref);
  EXPECT_EQ(e.mask, mask);
}

TEST(MoeExpert, GatePickingGeometricOrNoEncodingsIsTheGeometricAnswer) {
  Fixture f({.learned_experts = 3, .forced_expert = 0});
  Mat3 R;
  Vec3 t;
  constructed_pose(1, R, t);
  Edge e = make_edge(R, 0.4 * t, 120);
  PoseHypothesis h = f.expert.propose(input_of(e, &f.pair), e.mask);
  EXPECT_TRUE(f.expert.last().gated);
  EXPECT_EQ(f.expert.last().chosen, 0);
  EXPECT_STRNE(h.reason, "learned expert");
  h = f.expert.propose(input_of(e, nullptr), e.mask);
  EXPECT_FALSE(f.expert.last().gated);
}

TEST(MoeExpert, LearnedExpertsNKeepsTheGateToTheFirstN) {
  // The gate wants expert 3; with only the first 2 allowed the tie of the
  // others goes to the geometric one, and in `learned` mode to expert 1.
  Fixture moe({.learned_experts = 3, .forced_expert = 3}, ExpertMode::kMoe, 2);
  Fixture learned({.learned_experts = 3, .forced_expert = 3}, ExpertMode::kLearned, 2);
  Mat3 R;
  Vec3 t;
  constructed_pose(1, R, t);
  Edge e = make_edge(R, 0.4 * t, 120);
  (void)moe.expert.propose(input_of(e, &moe.pair), e.mask);
  EXPECT_EQ(moe.expert.last().chosen, 0);
  (void)learned.expert.propose(input_of(e, &learned.pair), e.mask);
  EXPECT_EQ(learned.expert.last().chosen, 1);
  MoeExpert too_many;
  EXPECT_FALSE(
      too_many.configure_model(moe.bundle, moe.encodings.features_desc(), {ExpertMode::kMoe, 4, kFocalPx}).ok());
}

TEST(MoeExpert, AllModeMeasuresEveryExpertAgainstTheChosenOne) {
  Fixture f({.learned_experts = 3, .forced_expert = 1}, ExpertMode::kAll);
  Mat3 R;
  Vec3 t;
  constructed_pose(1, R, t);
  Edge e = make_edge(R, 0.4 * t, 120);
  (void)f.expert.propose(input_of(e, &f.pair), e.mask);
  const MoeDecision& d = f.expert.last();
  EXPECT_NEAR(d.rotation_diff_deg[1], 0.0, 1e-9);
  // Expert k rotates k * 0.01 rad about y: k - 1 steps from expert 1.
  EXPECT_NEAR(d.rotation_diff_deg[2], 0.01 * 57.29577951308232, 1e-4);
  EXPECT_NEAR(d.rotation_diff_deg[3], 0.02 * 57.29577951308232, 1e-4);
}

TEST(ExpertUsage, BinsByTranslationAndRotation) {
  ExpertUsage u;
  u.configure(2);
  u.add(0, false, 0.005, 0.1);
  u.add(2, true, 0.05, 1.5);
  u.add(2, false, 1.0, 10.0);
  u.add(7, false, 1.0, 1.0);  // no such expert: ignored
  EXPECT_EQ(u.pairs(), 3u);
  EXPECT_EQ(u.fallbacks(), 1u);
  EXPECT_EQ(u.chosen(0), 1u);
  EXPECT_EQ(u.chosen(2), 2u);
  EXPECT_EQ(u.by_translation(0, 0), 1u);
  EXPECT_EQ(u.by_translation(2, 2), 1u);
  EXPECT_EQ(u.by_translation(2, 4), 1u);
  EXPECT_EQ(u.by_rotation(2, 3), 1u);
  EXPECT_EQ(u.by_rotation(2, 4), 1u);
  EXPECT_NE(u.summary().find("learned 2        2  | 0 0 1 0 1 | 0 0 0 1 1"), std::string::npos) << u.summary();
}

TEST(ModelEmbedding, BuildTimeModelIsEmbeddedByteForByte) {
  const auto embedded = uno::embedded::test_model();
  const auto expected = nn::test::ConstructedModel({.learned_experts = 2, .forced_expert = 1}).bytes();
  ASSERT_EQ(embedded.size(), expected.size());
  EXPECT_TRUE(std::equal(embedded.begin(), embedded.end(), expected.begin()));
  auto model = Model::from_bytes(embedded, "embedded test model");
  ASSERT_TRUE(model.ok()) << model.error().message;
  EXPECT_EQ((*model)->learned_experts(), 2);
  EXPECT_TRUE((*model)->has("gate"));
  EXPECT_FALSE((*model)->has("depth"));
  // This repository has no default model yet: nothing is embedded.
  auto none = Model::embedded();
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(*none, nullptr);
}

TEST(ModelEmbedding, DamagedBytesAreAnErrorNamingTheModel) {
  auto bytes = nn::test::ConstructedModel().bytes();
  bytes.resize(bytes.size() - 9);
  auto model = Model::from_bytes(bytes, "robot.unomodel");
  ASSERT_FALSE(model.ok());
  EXPECT_EQ(model.error().code, ErrorCode::kUsage);
  EXPECT_NE(model.error().message.find("robot.unomodel"), std::string::npos);
  EXPECT_NE(model.error().message.find("truncated"), std::string::npos) << model.error().message;
}

}  // namespace
}  // namespace uno::moe
