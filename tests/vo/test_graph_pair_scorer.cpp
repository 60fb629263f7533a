// GraphPairScorer: the gumbel graph's keep logits from the model's graph
// network on remembered keyframe outputs, with a network whose weights the
// test constructs (every weight 0, the keep bias chosen: a known logit).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "../nn/constant_network.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "support/allocation_counter.hpp"
#include "vo/graph_pair_scorer.hpp"
#include "vo/pair_selection.hpp"

namespace uno::test {
namespace {

constexpr nn::QuantParams kQ{0.05f, 0};

struct Scorer {
  explicit Scorer(std::int32_t keep_bias) : net(nn::networks::graph_scorer_spec(), kQ) {
    net.set_bias("keep", 0, keep_bias);
    const nn::TensorDesc descriptor{nn::Shape{nn::networks::kDescriptorRows, nn::networks::kDescriptorCols,
                                              nn::networks::kFeatureChannels},
                                    kQ};
    EXPECT_TRUE(scorer.configure(net.values(), descriptor).ok());
  }
  nn::test::ConstantNetwork net;
  nn::GraphScorer scorer;
};

const std::vector<std::int8_t> kDescriptor(kScorerDescriptorBytes, 7);
const std::vector<std::int8_t> kState(kScorerStateBytes, 0);

TEST(GraphPairScorer, GivesTheNetworksLogitForRememberedKeyframesAndNaNOtherwise) {
  Scorer net(60);  // logit 60 x 0.05 = 3
  GraphPairScorer scorer(net.scorer);
  EXPECT_TRUE(scorer.remember(10, kDescriptor, kState));
  EXPECT_TRUE(scorer.remember(20, kDescriptor, kState));
  EXPECT_FALSE(scorer.remember(30, std::span(kDescriptor).first(10), kState));
  EXPECT_NEAR(scorer.keep_logit(WindowPair{0, 1, 10, 20}), 3.0f, 1e-5f);
  EXPECT_TRUE(std::isnan(scorer.keep_logit(WindowPair{0, 1, 10, 30})));
  // The oldest remembered keyframe gives way once every slot is taken.
  for (int k = 0; k < kScorerSlots - 1; ++k) EXPECT_TRUE(scorer.remember(100 + k, kDescriptor, kState));
  EXPECT_TRUE(std::isnan(scorer.keep_logit(WindowPair{0, 1, 10, 20})));
  EXPECT_NEAR(scorer.keep_logit(WindowPair{0, 1, 20, 100}), 3.0f, 1e-5f);
  scorer.clear();
  EXPECT_TRUE(std::isnan(scorer.keep_logit(WindowPair{0, 1, 20, 100})));
}

// The network forced to keep selects the dense graph, forced to drop the
// chain one; selecting allocates nothing.
TEST(GraphPairScorer, AKeepingNetworkSelectsEveryPairAndADroppingOneNone) {
  KeyframeWindow window;
  window.configure(4, false);
  const std::vector<std::uint32_t> ids{1, 2, 3, 4};
  const std::vector<Vec2> xy(4, Vec2::Zero());
  for (int k = 0; k < kWindowKeyframes; ++k) {
    WindowKeyframe record;
    record.frame_index = static_cast<std::uint64_t>(k);
    window.push(record, ids, xy);
  }
  for (const std::int32_t bias : {60, -60}) {
    Scorer net(bias);
    GraphPairScorer scorer(net.scorer);
    for (int k = 0; k < kWindowKeyframes; ++k)
      ASSERT_TRUE(scorer.remember(static_cast<std::uint64_t>(k), kDescriptor, kState));
    PairSelectionInput input;
    input.policy = GraphPolicy::kGumbel;
    input.scorer = &scorer;
    const std::size_t before = allocation_count();
    const PairSelection s = select_pairs(window, input);
    EXPECT_EQ(allocation_count(), before);
    EXPECT_EQ(s.count, bias > 0 ? kMaxWindowPairs : 0);
  }
}

}  // namespace
}  // namespace uno::test
