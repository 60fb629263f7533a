// KLT drift against exact ground truth: corners of the first frame of a
// synthetic sequence are tracked frame to frame (as the odometry does, each
// frame from the previous one) and compared with the true projection of
// their 3D point (ground-truth depth and poses) at each track age.
//
// What it shows (measured 2026-12-18, median / p90 px at age 1, 10, 20):
//   handheld 0.024 / 0.057, 0.039 / 0.085, 0.052 / 0.28
//   drone    0.060 / 0.16,  1.1 / 1.9,     1.5 / 2.6
//   car      0.13 / 0.43,   0.66 / 1.3,    1.7 / 4.1
// Starting KLT at the true position changes none of these: the bias is in
// the translation-only patch model under the patch's deformation (the
// drone's roll, the car's zoom), accumulated by chaining, not in
// convergence. Refining each track against its first patch with an affine
// warp (affine_patch_refiner.hpp, as the odometry does) removes most of it
// where there is deformation, and leaves the slow handheld tracks as they were:
//   handheld 0.032 / 0.083, 0.039 / 0.091, 0.045 / 0.13
//   drone    0.025 / 0.064, 0.040 / 0.10,  0.058 / 0.16
//   car      0.046 / 0.15,  0.19 / 0.47,   0.86 / 3.0
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "frontend/affine_patch_refiner.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

constexpr int kFrames = 21;
constexpr int kLevels = 4;
constexpr int kCellPx = 32;
constexpr int kBorderPx = 8;
constexpr int kMaxCorners = 400;
// Corners on a depth edge have no single true depth: within this many
// pixels the ground-truth depth must stay within kSmoothDepthRel of the centre's.
constexpr int kSmoothRadiusPx = 4;
constexpr double kSmoothDepthRel = 0.05;
// A track whose true projection lands on a surface this much nearer is occluded.
constexpr double kOccludedDepthRel = 0.02;

struct DriftAtAge {
  double median_px = 0.0;
  double p90_px = 0.0;
  std::size_t tracks = 0;
};

struct TrackedPoint {
  Vec3 p_world;
  Vec2f uv_px;
  bool alive = true;
  PatchTemplate patch;
};

float depth_at(std::span<const float> depth_m, int width, int u, int v) {
  return depth_m[static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u)];
}

bool on_smooth_surface(std::span<const float> depth_m, int width, int height, int u, int v) {
  const float centre = depth_at(depth_m, width, u, v);
  for (int dv = -kSmoothRadiusPx; dv <= kSmoothRadiusPx; ++dv) {
    for (int du = -kSmoothRadiusPx; du <= kSmoothRadiusPx; ++du) {
      const float d = depth_at(depth_m, width, std::clamp(u + du, 0, width - 1), std::clamp(v + dv, 0, height - 1));
      if (std::abs(d - centre) > kSmoothDepthRel * centre) return false;
    }
  }
  return true;
}

// The first frame's corners with a well-defined depth, as 3D points.
std::vector<TrackedPoint> seed_points(const SyntheticSequence& sequence, const Frame& frame) {
  const SyntheticConfig& config = sequence.config();
  CornerDetector detector;
  EXPECT_TRUE(detector.configure(config.width, config.height, kCellPx, kBorderPx).ok());
  std::vector<Corner> corners(kMaxCorners);
  const int found = detector.detect(frame.image, {}, std::span<Corner>(corners.data(), corners.size()));
  const std::span<const float> depth_m = sequence.depth_m();
  std::vector<TrackedPoint> points;
  for (int k = 0; k < found; ++k) {
    const int u = static_cast<int>(std::lround(corners[k].uv_px.x()));
    const int v = static_cast<int>(std::lround(corners[k].uv_px.y()));
    const float d = depth_at(depth_m, config.width, u, v);
    Vec3 bearing;
    if (!(d > 0.0f) || !on_smooth_surface(depth_m, config.width, config.height, u, v)) continue;
    if (!sequence.camera().unproject(corners[k].uv_px.cast<double>(), &bearing)) continue;
    const Vec3 p_cam = bearing / bearing.z() * static_cast<double>(d);
    TrackedPoint point;
    point.p_world = sequence.groundtruth()[frame.index].T_world_cam * p_cam;
    point.uv_px = corners[k].uv_px;
    AffinePatchRefiner().make_template(frame.image, corners[k].uv_px, &point.patch);
    points.push_back(point);
  }
  return points;
}

// refine: each KLT result refined against the track's first patch.
std::vector<DriftAtAge> measure_drift(MotionProfile profile, bool refine) {
  SyntheticConfig config;
  config.profile = profile;
  config.frames = kFrames;
  config.render_depth = true;
  auto created = SyntheticSequence::create(config);
  EXPECT_TRUE(created.ok());
  if (!created.ok()) return {};
  SyntheticSequence& sequence = **created;
  const Camera& camera = sequence.camera();
  ImagePyramid pyramids[2];
  for (ImagePyramid& p : pyramids) EXPECT_TRUE(p.configure(config.width, config.height, kLevels).ok());
  KltTracker klt;
  EXPECT_TRUE(klt.configure(kMaxCorners, KltParams{}).ok());
  const AffinePatchRefiner refiner;

  std::vector<TrackedPoint> points;
  std::vector<Vec2f> prev_uv, cur_uv;
  std::vector<TrackStatus> status(kMaxCorners);
  std::vector<DriftAtAge> drift(kFrames);
  for (int f = 0; f < kFrames; ++f) {
    auto frame = sequence.next();
    EXPECT_TRUE(frame.ok() && frame->has_value());
    if (!frame.ok() || !frame->has_value()) return {};
    pyramids[f % 2].build((*frame)->image);
    if (f == 0) {
      points = seed_points(sequence, **frame);
      continue;
    }
    prev_uv.clear();
    for (const TrackedPoint& p : points) prev_uv.push_back(p.uv_px);
    cur_uv = prev_uv;
    klt.track(pyramids[(f - 1) % 2], pyramids[f % 2], prev_uv, cur_uv, std::span<TrackStatus>(status.data(), prev_uv.size()));
    const SE3 T_cam_world = sequence.groundtruth()[static_cast<std::size_t>(f)].T_world_cam.inverse();
    std::vector<double> errors_px;
    for (std::size_t i = 0; i < points.size(); ++i) {
      TrackedPoint& p = points[i];
      p.uv_px = cur_uv[i];
      if (!p.alive || status[i] != TrackStatus::kTracked) {
        p.alive = false;
        continue;
      }
      if (refine) (void)refiner.refine((*frame)->image, &p.patch, &p.uv_px);
      const Vec3 p_cam = T_cam_world * p.p_world;
      Vec2 truth;
      if (!camera.project(p_cam, &truth) || !camera.in_image(truth)) {
        p.alive = false;
        continue;
      }
      const float seen_m = depth_at(sequence.depth_m(), config.width, static_cast<int>(std::lround(truth.x())),
                                    static_cast<int>(std::lround(truth.y())));
      if (seen_m < (1.0 - kOccludedDepthRel) * p_cam.z()) {
        p.alive = false;
        continue;
      }
      errors_px.push_back((p.uv_px.cast<double>() - truth).norm());
    }
    if (errors_px.empty()) continue;
    std::sort(errors_px.begin(), errors_px.end());
    drift[static_cast<std::size_t>(f)] = {errors_px[errors_px.size() / 2], errors_px[errors_px.size() * 9 / 10],
                                          errors_px.size()};
  }
  for (const int age : {1, 5, 10, 20}) {
    const DriftAtAge& d = drift[static_cast<std::size_t>(age)];
    std::printf("[ synthetic %s ] KLT%s error at track age %2d: median %.3f px, p90 %.3f px (%zu tracks)\n",
                to_string(profile), refine ? " + affine refinement" : "", age, d.median_px, d.p90_px, d.tracks);
  }
  return drift;
}

// Slow handheld motion: sub-tenth-of-a-pixel tracks after 10 and 20 frames.
TEST(KltDrift, HandheldTracksStayWithinATenthOfAPixel) {
  const std::vector<DriftAtAge> drift = measure_drift(MotionProfile::kHandheld, false);
  ASSERT_EQ(drift.size(), static_cast<std::size_t>(kFrames));
  EXPECT_GT(drift[1].tracks, 100u);
  EXPECT_LE(drift[1].median_px, 0.04);
  EXPECT_LE(drift[10].median_px, 0.06);
  EXPECT_LE(drift[20].median_px, 0.08);
}

// Aggressive drone and car motion drift by about a pixel in 10 frames
// (see the top of this file): regression bounds, not goals.
TEST(KltDrift, DroneAndCarDriftNoWorseThanToday) {
  for (const MotionProfile profile : {MotionProfile::kDrone, MotionProfile::kCar}) {
    const std::vector<DriftAtAge> drift = measure_drift(profile, false);
    ASSERT_EQ(drift.size(), static_cast<std::size_t>(kFrames));
    EXPECT_GT(drift[1].tracks, 50u) << to_string(profile);
    EXPECT_LE(drift[1].median_px, 0.2) << to_string(profile);
    EXPECT_LE(drift[10].median_px, 1.5) << to_string(profile);
  }
}

// The refinement against the first patch: where KLT drifts (drone, car)
// at least half of it is gone after 10 frames, the drone's tracks stay
// within a tenth of a pixel, and the slow handheld ones stay where they were.
TEST(KltDrift, AffineRefinementAgainstTheFirstPatchRemovesMostOfTheDrift) {
  for (const MotionProfile profile : {MotionProfile::kHandheld, MotionProfile::kDrone, MotionProfile::kCar}) {
    const std::vector<DriftAtAge> klt = measure_drift(profile, false);
    const std::vector<DriftAtAge> refined = measure_drift(profile, true);
    ASSERT_EQ(refined.size(), static_cast<std::size_t>(kFrames));
    EXPECT_LE(refined[10].median_px, std::max(0.5 * klt[10].median_px, 0.06)) << to_string(profile);
    EXPECT_LE(refined[20].p90_px, klt[20].p90_px) << to_string(profile);
  }
  const std::vector<DriftAtAge> drone = measure_drift(MotionProfile::kDrone, true);
  EXPECT_LE(drone[10].median_px, 0.1);
  EXPECT_LE(drone[20].median_px, 0.1);
}

}  // namespace
}  // namespace uno
