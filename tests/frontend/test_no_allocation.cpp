// The front-end's per-frame calls must not touch the heap once configured.
// test_frontend links the counting operator new (tests/support).
#include <gtest/gtest.h>

#include <vector>

#include "support/allocation_counter.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/gradient.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

TEST(FrontendAllocation, BuildDetectTrackDoNotAllocate) {
  constexpr int kWidth = 640;
  constexpr int kHeight = 480;
  const test::SmoothTexture texture(1);
  const Image frame0 = texture.render(kWidth, kHeight);
  const Image frame1 = texture.render(kWidth, kHeight, 3.3, -1.2, 4.0);

  ImagePyramid prev;
  ImagePyramid cur;
  CornerDetector detector;
  KltTracker klt;
  GradientImage gradients;
  ASSERT_TRUE(prev.configure(kWidth, kHeight, 4).ok());
  ASSERT_TRUE(cur.configure(kWidth, kHeight, 4).ok());
  ASSERT_TRUE(detector.configure(kWidth, kHeight, 32, 8).ok());
  ASSERT_TRUE(klt.configure(512, KltParams{}).ok());
  ASSERT_TRUE(gradients.configure(kWidth, kHeight).ok());
  std::vector<Corner> corners(512);
  std::vector<Vec2f> prev_uv(512);
  std::vector<Vec2f> cur_uv(512);
  std::vector<TrackStatus> status(512);

  const std::size_t before = test::allocation_count();
  int tracked = 0;
  for (int repeat = 0; repeat < 2; ++repeat) {
    prev.build(frame0.view());
    cur.build(frame1.view());
    gradients.compute(frame0.view());
    const int n = detector.detect(prev.level(0), std::span<const Vec2f>(prev_uv.data(), 3), corners);
    for (int i = 0; i < n; ++i) prev_uv[static_cast<std::size_t>(i)] = cur_uv[static_cast<std::size_t>(i)] = corners[static_cast<std::size_t>(i)].uv_px;
    const auto count = static_cast<std::size_t>(n);
    klt.track(prev, cur, std::span<const Vec2f>(prev_uv.data(), count), std::span<Vec2f>(cur_uv.data(), count),
              std::span<TrackStatus>(status.data(), count));
    for (std::size_t i = 0; i < count; ++i) tracked += status[i] == TrackStatus::kTracked ? 1 : 0;
  }
  const std::size_t after = test::allocation_count();
  EXPECT_EQ(after - before, 0u);
  EXPECT_GT(tracked, 400);  // the calls did real work
}

}  // namespace
}  // namespace uno
