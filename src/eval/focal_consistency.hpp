// FocalConsistency: how well a calibration's focal length agrees with a
// sequence's images and its ground-truth poses, independently of any
// pose estimate of ours.
//
// Why: a sub-millimetre trajectory needs the focal length to a fraction of
// a percent (bench/experiments/2026-12-20-calibration-sensitivity.md),
// and a dataset whose ground truth and calibration disagree makes every
// estimator look wrong in a way no tuning fixes. With the true poses held,
// the only unknowns left are the points: if the images agree with the
// poses, the reprojection error is smallest at the calibrated focal length.
//
// Method: tracks are born in batches (corners of one frame) and followed
// with the front-end's own tracker (pyramidal KLT, then the affine
// refinement against the first patch) for `views` frames. For each focal
// scale s on a fixed grid, every track's normalised observations are
// divided by s (the focal length multiplied by s, the principal point
// kept), the point is triangulated from all its views with the
// ground-truth poses, and the reprojection error (pixels at the scaled
// focal length) is summed. Tracks with an error above inlier_px at s = 1
// are left out of every scale, so all scales are compared on the same
// observations. The best scale is the vertex of the parabola through the
// grid's minimum and its neighbours.
//
// Pure rotation is what ties pixels to the focal length: a sequence that
// only drives forward (KITTI 06) gives a flat curve. Exact for a pinhole
// without distortion; for a distorted model the scale applies to the
// undistorted image plane.
//
// Offline evaluation code: it allocates (per batch, per track).
#pragma once

#include <array>
#include <vector>

#include "frontend/affine_patch_refiner.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "uno/camera/camera.hpp"
#include "uno/image_view.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno {

// Focal scales 0.97, 0.975, ..., 1.03: step kFocalScanCentre is exactly 1
// (the calibration as given), which every track is gated on first.
constexpr int kFocalScanSteps = 13;
constexpr int kFocalScanCentre = kFocalScanSteps / 2;
constexpr double kFocalScanStep = 0.005;
constexpr double kFocalScanObservableRise = 1.1;

struct FocalScanOptions {
  int views = 6;          // frames each batch is followed for after its birth frame
  int max_tracks = 400;   // corners per batch
  int grid_cell_px = 32;  // corner grid (the front-end's default)
  int pyramid_levels = 4;
  double inlier_px = 2.0;  // a track's worst reprojection error at the calibrated focal length
};

struct FocalScan {
  std::array<double, kFocalScanSteps> scale{};
  std::array<double, kFocalScanSteps> rms_px{};
  int batches = 0;
  int tracks = 0;
  int observations = 0;
  // Whether the images constrain the focal length: the minimum is inside
  // the grid and both of its ends are at least kFocalScanObservableRise
  // above it. A sequence without rotation (driving straight, hovering)
  // gives a flat curve, and then best_scale means nothing.
  bool observable = false;
  double best_scale = 1.0;  // parabola vertex through the minimum and its neighbours
};

class FocalConsistency {
 public:
  explicit FocalConsistency(const Camera& camera) : camera_(camera) {}
  Status configure(const FocalScanOptions& options = {});
  // Frames in order, each with its ground-truth camera-to-world pose.
  Status add_frame(const ImageView& image, const SE3& T_world_cam);
  // The scan over the batches completed so far.
  FocalScan scan() const;

 private:
  // A lost track is never picked up again, so track t was seen in views
  // 0 .. xy[t].size() - 1.
  struct Batch {
    std::vector<SE3> T_cam_world;       // birth view first
    std::vector<std::vector<Vec2>> xy;  // per track, one per view that saw it
  };
  void start_batch(const ImageView& image, const SE3& T_world_cam);
  void track(const ImageView& image, const SE3& T_world_cam);
  bool track_views(const Batch& batch, int t, double scale, std::vector<SE3>* poses, std::vector<Vec2>* xy) const;
  // Sum of squared pixel errors of track t at the focal scale, or a negative
  // value when it cannot be triangulated.
  double track_error(const Batch& batch, int t, double scale, double* worst_px, int* views) const;

  Camera camera_;
  FocalScanOptions options_;
  std::array<ImagePyramid, 2> pyramids_;
  int current_ = 0;
  CornerDetector detector_;
  KltTracker klt_;
  AffinePatchRefiner refiner_;
  std::vector<Corner> corners_;
  std::vector<PatchTemplate> patches_;
  std::vector<Vec2f> uv_;
  std::vector<Vec2f> guess_uv_;
  std::vector<TrackStatus> status_;
  std::vector<int> track_of_;  // live point -> track index in the batch
  Batch batch_;
  std::vector<Batch> done_;
};

}  // namespace uno
