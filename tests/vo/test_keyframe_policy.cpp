#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "frontend/corner_detector.hpp"
#include "uno/odometry_config.hpp"
#include "vo/keyframe_policy.hpp"
#include "vo/vo_params.hpp"

namespace uno {
namespace {

constexpr int kTracks = 100;
constexpr double kDepthM = 10.0;
// A detector grid that holds more than kTracks: the capacity is the limit.
constexpr int kLargeGridCells = 1000;

// `count` tracks (capacity and count), each with a landmark kDepthM in front
// of the camera at the origin, and a window whose newest keyframe sits there.
struct Scene {
  explicit Scene(int count = kTracks, int grid_cells = kLargeGridCells) {
    tracks.configure(count);
    window.configure(count);
    for (int i = 0; i < count; ++i) {
      const Vec2 xy(0.01 * (i % 10) - 0.05, 0.01 * (i / 10) - 0.05);
      tracks.add(static_cast<std::uint32_t>(i), Vec2f(100.0f + i, 100.0f), xy, TrackOrigin{});
      tracks.set_point(i, Vec3(xy.x() * kDepthM, xy.y() * kDepthM, kDepthM), 3.0);
    }
    WindowKeyframe keyframe;
    window.push(keyframe, tracks.ids(), tracks.xy_norm());
    policy.configure(count, grid_cells);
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

// Keeps the first `count` tracks; the landmark rule is told that is all
// there was, so only the re-detection trigger can fire.
void keep_first(Scene& s, int count) {
  std::vector<std::uint8_t> keep(static_cast<std::size_t>(s.tracks.size()), 0);
  for (int i = 0; i < count; ++i) keep[static_cast<std::size_t>(i)] = 1;
  s.tracks.compact(keep);
  s.policy.mark(0, count);
}

int grid_cells(int width, int height) {
  CornerDetector detector;
  EXPECT_TRUE(detector.configure(width, height, OdometryConfig{}.grid_cell_px, kCornerBorderPx).ok());
  return detector.cells_x() * detector.cells_y();
}

// Issue 28's soak: at 320x240 (80 cells) 400 tracks, or 0.8 x 400, are out
// of reach and every tracked frame was a keyframe. The trigger compares with
// what the grid holds, 4 tracks per 3 cells: 0.8 x 106 there.
TEST(KeyframePolicy, TheRedetectTriggerComparesWithWhatTheGridHolds) {
  const int capacity = OdometryConfig{}.max_features;
  const int cells = grid_cells(320, 240);
  ASSERT_EQ(cells, 80);
  Scene small(capacity, cells);
  keep_first(small, 86);  // 0.8 * 106 = 84.8
  EXPECT_FALSE(small.wants(1, Vec3::Zero()));
  keep_first(small, 84);
  EXPECT_TRUE(small.wants(1, Vec3::Zero()));
}

// The shared sequences' sizes: the grid holds the capacity, so the trigger
// is 0.8 x max_features as it always was (and the trajectories' bits stay).
TEST(KeyframePolicy, AtTheSharedImageSizesTheTriggerIsTheCapacity) {
  const int capacity = OdometryConfig{}.max_features;
  const int redetect_below = static_cast<int>(vo_params::kRedetectRatio * capacity);  // 320
  for (const auto& [width, height] : {std::pair{640, 480}, {752, 480}, {1226, 370}, {1241, 376}}) {
    Scene s(capacity, grid_cells(width, height));
    keep_first(s, redetect_below);
    EXPECT_FALSE(s.wants(1, Vec3::Zero())) << width << "x" << height;
    keep_first(s, redetect_below - 1);
    EXPECT_TRUE(s.wants(1, Vec3::Zero())) << width << "x" << height;
  }
}

TEST(KeyframePolicy, AnEmptyWindowCountsAsMoved) {
  Scene s;
  s.window.clear();
  EXPECT_TRUE(s.wants(static_cast<std::uint64_t>(vo_params::kKeyframeMaxGap), Vec3::Zero()));
}

}  // namespace
}  // namespace uno
