// After the first frame, rendering a synthetic frame touches no heap. This
// binary links the counting operator new (tests/support) to check it.
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "support/synthetic_config.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

TEST(SyntheticAllocation, NextAndRenderFrameDoNotAllocate) {
  for (MotionProfile profile : {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld}) {
    SyntheticConfig c = test::synthetic_config(profile, 6, 128, 96);
    c.render_depth = true;
    auto created = SyntheticSequence::create(c);
    ASSERT_TRUE(created.ok());
    SyntheticSequence& seq = **created;
    ASSERT_TRUE(seq.next().ok());  // warm-up
    const std::size_t before = test::allocation_count();
    for (int i = 1; i < 6; ++i) {
      auto f = seq.next();
      ASSERT_TRUE(f.ok() && f->has_value());
    }
    ASSERT_TRUE(seq.render_frame(2).ok());
    EXPECT_EQ(test::allocation_count() - before, 0u) << to_string(profile);
  }
}

}  // namespace
}  // namespace uno
