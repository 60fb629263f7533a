// The real sequences of ../shared/data, when present: each opens as the
// shared layout with the frame count of the data README, its first frame
// decodes at the calibrated size, and the ground truth covers every frame.
#include <algorithm>
#include <cstdlib>
#include <limits>
#include <ostream>
#include <string>

#include <gtest/gtest.h>

#include "dataset/image_list_source.hpp"
#include "support/test_data.hpp"
#include "uno/tools/dataset.hpp"

namespace uno::test {
namespace {

struct SharedSequence {
  const char* name;
  std::uint64_t frames;
};

// Names the sequence in test output instead of dumping its bytes.
void PrintTo(const SharedSequence& sequence, std::ostream* os) { *os << sequence.name; }

// The frame counts of the README table.
constexpr SharedSequence kSequences[] = {
    {"kitti06_0000_0050", 51}, {"kitti01_0000_0050", 51}, {"euroc_v101_first95", 95},
    {"tartanair_P000_189", 189}, {"dev_car", 120},          {"dev_drone", 150},
    {"dev_handheld", 150},       {"tsukuba_matlab150", 150},
};

// A ground-truth pose counts for a frame when stamped this close to it:
// EuRoC's poses are at the image stamps within a microsecond.
constexpr TimeNs kGroundtruthMatchNs = 1'000'000;

TimeNs nearest_gap_ns(const Trajectory& trajectory, TimeNs t_ns) {
  TimeNs best = std::numeric_limits<TimeNs>::max();
  for (const StampedPose& pose : trajectory) best = std::min<TimeNs>(best, std::llabs(pose.t_ns - t_ns));
  return best;
}

class SharedData : public ::testing::TestWithParam<SharedSequence> {};

TEST_P(SharedData, OpensWithItsFramesAndGroundtruth) {
  const SharedSequence& sequence = GetParam();
  UNO_REQUIRE_SEQUENCE(dir, sequence.name);
  ASSERT_TRUE(looks_like_dataset(dir.string()));
  auto dataset = open_dataset(dir.string());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  EXPECT_EQ(dataset->layout, DatasetLayout::kShared);
  FrameSource& source = *dataset->source;
  ASSERT_EQ(source.frame_count(), sequence.frames);

  auto first = source.next();
  ASSERT_TRUE(first.ok()) << first.error().message;
  ASSERT_TRUE(first->has_value());
  EXPECT_EQ((*first)->image.width, source.camera().width());
  EXPECT_EQ((*first)->image.height, source.camera().height());

  // Every frame has its ground-truth pose (EuRoC's file adds some around them).
  ASSERT_TRUE(dataset->groundtruth.has_value());
  EXPECT_GE(dataset->groundtruth->size(), sequence.frames);
  const auto* list = dynamic_cast<const dataset::ImageListSource*>(&source);
  ASSERT_NE(list, nullptr) << source.describe();
  const auto& frames = list->frames();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    EXPECT_LE(nearest_gap_ns(*dataset->groundtruth, frames[i].t_ns), kGroundtruthMatchNs) << "frame " << i;
  }
}

INSTANTIATE_TEST_SUITE_P(Sequences, SharedData, ::testing::ValuesIn(kSequences),
                         [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace uno::test
