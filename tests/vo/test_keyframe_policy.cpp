#include <vector>

#include <gtest/gtest.h>

#include "vo/keyframe_policy.hpp"
#include "vo/vo_params.hpp"

namespace uno {
namespace {

constexpr int kTracks = 100;
constexpr double kDepthM = 10.0;

// kTracks tracks, each with a landmark kDepthM in front of the camera at
// the origin, and a window whose newest keyframe sits there.
struct Scene {
  Scene() {
    tracks.configure(kTracks);
    window.configure(kTracks);
    for (int i = 0; i < kTracks; ++i) {
      const Vec2 xy(0.01 * (i % 10) - 0.05, 0.01 * (i / 10) - 0.05);
      tracks.add(static_cast<std::uint32_t>(i), Vec2f(100.0f + i, 100.0f), xy, TrackOrigin{});
      tracks.set_point(i, Vec3(xy.x() * kDepthM, xy.y() * kDepthM, kDepthM), 3.0);
    }
    WindowKeyframe keyframe;
    window.push(keyframe, tracks.ids(), tracks.xy_norm());
    policy.configure(kTracks);
    policy.mark(0, tracks.points());
  }
  bool wants(std::uint64_t frame, const Vec3& camera_m) {
    return policy.wants_keyframe(tracks, window, frame, SE3(Mat3::Identity(), camera_m));
  }
  TrackSet tracks;
  KeyframeWindow window;
  KeyframePolicy policy;
};

TEST(KeyframePolicy, FewerLandmarksMakeAKeyframe) {
  Scene s;
  EXPECT_FALSE(s.wants(1, Vec3::Zero()));
  const int lost = kTracks - static_cast<int>(vo_params::kKeyframePointRatio * kTracks) + 1;
  for (int i = 0; i < lost; ++i) s.tracks.clear_point(i);
  EXPECT_TRUE(s.wants(1, Vec3::Zero()));
}

// After the gap, a keyframe needs motion of kKeyframeMinMotionDepthRatio of
// the median landmark depth: a hovering camera adds none.
TEST(KeyframePolicy, TheGapRuleWaitsForMotion) {
  Scene s;
  const double needed_m = vo_params::kKeyframeMinMotionDepthRatio * kDepthM;
  const auto gap = static_cast<std::uint64_t>(vo_params::kKeyframeMaxGap);
  EXPECT_FALSE(s.wants(gap - 1, Vec3(2.0 * needed_m, 0, 0)));
  EXPECT_FALSE(s.wants(gap, Vec3::Zero()));
  EXPECT_FALSE(s.wants(gap, Vec3(0.5 * needed_m, 0, 0)));
  EXPECT_TRUE(s.wants(gap, Vec3(0, 1.5 * needed_m, 0)));
  s.policy.mark(gap, s.tracks.points());
  EXPECT_FALSE(s.wants(gap + 1, Vec3(0, 1.5 * needed_m, 0)));
}

TEST(KeyframePolicy, TooFewTracksMakeAKeyframeForNewCorners) {
  Scene s;
  const int keep_count = static_cast<int>(vo_params::kRedetectRatio * kTracks) - 1;
  std::vector<std::uint8_t> keep(kTracks, 0);
  for (int i = 0; i < keep_count; ++i) keep[i] = 1;
  s.policy.mark(0, keep_count);  // the landmark rule alone would not fire
  s.tracks.compact(keep);
  EXPECT_TRUE(s.wants(1, Vec3::Zero()));
}

TEST(KeyframePolicy, AnEmptyWindowCountsAsMoved) {
  Scene s;
  s.window.clear();
  EXPECT_TRUE(s.wants(static_cast<std::uint64_t>(vo_params::kKeyframeMaxGap), Vec3::Zero()));
}

}  // namespace
}  // namespace uno
