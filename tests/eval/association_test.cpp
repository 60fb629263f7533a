#include <cmath>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "eval_test_util.hpp"

namespace uno {
namespace {

constexpr TimeNs kMs = 1'000'000;

// Poses whose x coordinate encodes their stamp, so pairs can be traced back.
Trajectory stamped(const std::vector<TimeNs>& t_ns) {
  Trajectory trajectory;
  for (const TimeNs t : t_ns) trajectory.push_back({t, SE3(Mat3::Identity(), Vec3(static_cast<double>(t), 0, 0))});
  return trajectory;
}

TimeNs gt_stamp(const PosePairs& pairs, std::size_t i) { return static_cast<TimeNs>(pairs.gt[i].translation().x()); }

TEST(AssociateByTime, PicksNearestDenserGroundTruthWithinTolerance) {
  std::vector<TimeNs> gt_t, est_t;
  for (int i = 0; i < 200; ++i) gt_t.push_back(i * 5 * kMs);     // 200 Hz
  for (int i = 0; i < 20; ++i) est_t.push_back(i * 50 * kMs + 2 * kMs);  // 20 Hz, 2 ms late
  const PosePairs pairs = associate_by_time(stamped(est_t), stamped(gt_t), 20 * kMs);
  ASSERT_EQ(pairs.size(), 20u);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(pairs.t_ns[i], est_t[i]);
    EXPECT_EQ(gt_stamp(pairs, i), est_t[i] - 2 * kMs);
  }
  EXPECT_EQ(associate_by_time(stamped(est_t), stamped(gt_t), 1 * kMs).size(), 0u);
}

TEST(AssociateByTime, EachGroundTruthPoseGoesToItsClosestEstimateOnly) {
  // Both estimates' nearest ground truth is t=1 s; the closer one keeps it.
  // (A global greedy matching would also pair 1.5 s with 0 s and cross.)
  const PosePairs pairs =
      associate_by_time(stamped({1100 * kMs, 1500 * kMs}), stamped({0, 1000 * kMs}), 2000 * kMs);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs.t_ns[0], 1100 * kMs);
  EXPECT_EQ(gt_stamp(pairs, 0), 1000 * kMs);
}

TEST(AssociateByTime, HandlesUnsortedInput) {
  const PosePairs pairs = associate_by_time(stamped({30 * kMs, 10 * kMs, 20 * kMs}),
                                            stamped({21 * kMs, 9 * kMs, 31 * kMs}), 5 * kMs);
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs.t_ns, (std::vector<TimeNs>{10 * kMs, 20 * kMs, 30 * kMs}));
  EXPECT_EQ(gt_stamp(pairs, 0), 9 * kMs);
  EXPECT_EQ(gt_stamp(pairs, 2), 31 * kMs);
}

TEST(AssociateByTime, RandomStampsGiveOneToOneMonotoneNearestPairs) {
  Prng prng(11);
  std::vector<TimeNs> gt_t, est_t;
  TimeNs t = 0;
  for (int i = 0; i < 300; ++i) gt_t.push_back(t += static_cast<TimeNs>(1 + prng.uniform(40)) * kMs);
  t = 0;
  for (int i = 0; i < 200; ++i) est_t.push_back(t += static_cast<TimeNs>(1 + prng.uniform(60)) * kMs);
  const TimeNs max_dt = 10 * kMs;
  const PosePairs pairs = associate_by_time(stamped(est_t), stamped(gt_t), max_dt);
  ASSERT_GT(pairs.size(), 50u);
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const TimeNs g = gt_stamp(pairs, i);
    EXPECT_LE(std::llabs(pairs.t_ns[i] - g), max_dt);
    if (i > 0) {
      EXPECT_GT(pairs.t_ns[i], pairs.t_ns[i - 1]);
      EXPECT_GT(g, gt_stamp(pairs, i - 1));  // monotone, hence one-to-one
    }
    for (const TimeNs other : gt_t) EXPECT_LE(std::llabs(pairs.t_ns[i] - g), std::llabs(pairs.t_ns[i] - other));
  }
}

TEST(AssociateByIndex, PairsTheCommonPrefix) {
  const PosePairs pairs = associate_by_index(stamped({1, 2, 3, 4}), stamped({7, 8, 9}));
  ASSERT_EQ(pairs.size(), 3u);
  EXPECT_EQ(pairs.est[2].translation().x(), 3.0);
  EXPECT_EQ(pairs.gt[2].translation().x(), 9.0);
}

}  // namespace
}  // namespace uno
