// After the first frame, rendering a synthetic frame touches no heap. This
// binary's global operator new counts allocations to check it.
#include <atomic>
#include <cstdlib>
#include <new>

#include <gtest/gtest.h>

#include "uno/synthetic.hpp"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace uno {
namespace {

TEST(SyntheticAllocation, NextAndRenderFrameDoNotAllocate) {
  for (MotionProfile profile : {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld}) {
    SyntheticConfig c;
    c.profile = profile;
    c.frames = 6;
    c.width = 128;
    c.height = 96;
    c.render_depth = true;
    auto created = SyntheticSequence::create(c);
    ASSERT_TRUE(created.ok());
    SyntheticSequence& seq = **created;
    ASSERT_TRUE(seq.next().ok());  // warm-up
    const long before = g_allocations.load();
    for (int i = 1; i < 6; ++i) {
      auto f = seq.next();
      ASSERT_TRUE(f.ok() && f->has_value());
    }
    ASSERT_TRUE(seq.render_frame(2).ok());
    EXPECT_EQ(g_allocations.load() - before, 0) << to_string(profile);
  }
}

}  // namespace
}  // namespace uno
