// Front-end on real frames from ../shared/data (skipped when absent).
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "support/test_data.hpp"
#include "uno/tools/image_io.hpp"

namespace uno {
namespace {

constexpr int kLevels = 4;
constexpr int kCellPx = 32;
constexpr int kBorderPx = 8;
constexpr std::size_t kMaxCorners = 1024;

std::vector<std::filesystem::path> sorted_images(const std::filesystem::path& sequence) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(sequence / "images"))
    if (entry.path().extension() == ".png") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

struct FrontendRun {
  int cells = 0;
  int corners = 0;
  int tracked = 0;       // kTracked: forward-backward consistent
  int left_view = 0;     // kOutOfImage: moved out of the frame, nothing to track
  float median_motion_px = 0.0f;
  int in_view() const { return corners - left_view; }
};

// Detects on frame `first` and tracks into frame `first + step`.
FrontendRun detect_and_track(const std::filesystem::path& sequence, std::size_t first, std::size_t step) {
  FrontendRun run;
  const auto files = sorted_images(sequence);
  EXPECT_GT(files.size(), first + step);
  if (files.size() <= first + step) return run;
  Image frame0;
  Image frame1;
  EXPECT_TRUE(read_gray_image(files[first].string(), &frame0).ok()) << files[first];
  EXPECT_TRUE(read_gray_image(files[first + step].string(), &frame1).ok()) << files[first + step];
  ImagePyramid prev;
  ImagePyramid cur;
  CornerDetector detector;
  KltTracker klt;
  EXPECT_TRUE(prev.configure(frame0.width(), frame0.height(), kLevels).ok());
  EXPECT_TRUE(cur.configure(frame1.width(), frame1.height(), kLevels).ok());
  EXPECT_TRUE(detector.configure(frame0.width(), frame0.height(), kCellPx, kBorderPx).ok());
  EXPECT_TRUE(klt.configure(static_cast<int>(kMaxCorners), KltParams{}).ok());
  prev.build(frame0.view());
  cur.build(frame1.view());

  std::vector<Corner> corners(kMaxCorners);
  run.cells = detector.cells_x() * detector.cells_y();
  run.corners = detector.detect(prev.level(0), {}, corners);
  std::vector<Vec2f> prev_uv;
  for (int i = 0; i < run.corners; ++i) prev_uv.push_back(corners[static_cast<std::size_t>(i)].uv_px);
  std::vector<Vec2f> cur_uv = prev_uv;
  std::vector<TrackStatus> status(prev_uv.size());
  klt.track(prev, cur, prev_uv, cur_uv, status);
  std::vector<float> motion;
  for (std::size_t i = 0; i < status.size(); ++i) {
    if (status[i] == TrackStatus::kOutOfImage) ++run.left_view;
    if (status[i] != TrackStatus::kTracked) continue;
    ++run.tracked;
    motion.push_back((cur_uv[i] - prev_uv[i]).norm());
  }
  if (!motion.empty()) {
    std::nth_element(motion.begin(), motion.begin() + static_cast<std::ptrdiff_t>(motion.size() / 2), motion.end());
    run.median_motion_px = motion[motion.size() / 2];
  }
  std::printf("[frontend] %s %zu->%zu: %d cells, %d corners, %d left the view, %d tracked with FB ok, "
              "median motion %.2f px\n",
              sequence.filename().c_str(), first, first + step, run.cells, run.corners, run.left_view, run.tracked,
              static_cast<double>(run.median_motion_px));
  return run;
}

TEST(FrontendRealData, Kitti06FirstPairTracksAMajority) {
  UNO_REQUIRE_SEQUENCE(sequence, "kitti06_0000_0050");
  const FrontendRun run = detect_and_track(sequence, 0, 1);
  // Most of the 1226x370 image is textured road, buildings and trees. The
  // car drives forward ~1 m per frame: points near the edges flow out of
  // the view (kOutOfImage) and the near road changes scale, which a
  // translation-only tracker without a motion prior cannot follow. A
  // majority of the corners that stay in view must track.
  EXPECT_GT(run.corners, run.cells / 2);
  EXPECT_GT(run.tracked, run.in_view() / 2);
  EXPECT_GT(run.median_motion_px, 5.0f);  // the car moves
}

TEST(FrontendRealData, TartanAirLowTextureStillYieldsTrackableCorners) {
  // Frame 50 looks down a corridor of plain walls; the per-cell floor still
  // finds corners in most cells. (Frames 0 -> 1 swing by ~140 px, beyond a
  // translation-only tracker without a motion prior.)
  UNO_REQUIRE_SEQUENCE(sequence, "tartanair_P000_189");
  const FrontendRun run = detect_and_track(sequence, 50, 1);
  EXPECT_GT(run.corners, run.cells / 2);
  EXPECT_GT(run.tracked, run.in_view() / 2);
}

TEST(FrontendRealData, EurocTracksAMajority) {
  UNO_REQUIRE_SEQUENCE(sequence, "euroc_v101_first95");
  const FrontendRun run = detect_and_track(sequence, 0, 2);
  // The drone hovers: nearly every corner must track.
  EXPECT_GT(run.corners, run.cells / 2);
  EXPECT_GT(run.tracked, run.corners * 9 / 10);
}

}  // namespace
}  // namespace uno
