// Tracker: the front-end's image side. Per frame it builds the image
// pyramid and judges the frame's quality (frontend/frame_quality.hpp),
// follows every track from the last frame it kept with KLT (and the affine
// patch refinement), and, when asked, detects new corners away from the
// existing tracks; for a tracking frame it finds the pose by PnP on the
// tracked landmarks. Owns the pyramids (the kept frame's and the new one),
// the detector, KLT, the refiner and their buffers, sized in configure().
//
// A frame is built, tracked, then kept (commit()) or dropped: a dropped
// frame (unusable, or one the pose could not be found in) leaves the last
// kept frame as the one the next frame is tracked from.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "frontend/affine_patch_refiner.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/frame_quality.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "frontend/shift_search.hpp"
#include "uno/camera/camera.hpp"
#include "uno/image.hpp"
#include "uno/image_view.hpp"
#include "uno/odometry_config.hpp"
#include "vo/stage_times.hpp"
#include "vo/track_pnp.hpp"
#include "vo/track_set.hpp"

namespace uno {

class Tracker {
 public:
  explicit Tracker(const Camera& camera) : camera_(camera) {}

  // times (not owned, may be nullptr): where the stages' CPU time is recorded.
  Status configure(const OdometryConfig& config, const PnpParams& pnp, StageTimes* times = nullptr);

  // Builds the frame's pyramid and moves the tracks into it (from the
  // second frame on); tracks KLT loses or that leave the camera's domain
  // are dropped. With T_cam_world_pred, the tracks that carry a landmark
  // start where it projects: that lets KLT converge under fast forward
  // motion.
  // build() + track() + commit().
  void next_frame(const ImageView& image, TrackSet& tracks, const SE3* T_cam_world_pred);

  // Builds the new frame's pyramid and judges it against the frames kept
  // so far. An exposure jump is compensated here (one gain and bias for
  // the frame, so that KLT's per-patch offset sees the usual contrast).
  FrameVerdict build(const ImageView& image);
  // Moves the tracks from the kept frame into the new one (as next_frame()).
  // skipped_frames: how many frames were dropped since the kept one; the
  // tracks without a landmark then start shifted by the landmarks'
  // predicted mean image motion, which grows with the gap.
  void track(TrackSet& tracks, const SE3* T_cam_world_pred, int skipped_frames = 0);
  // As track(), for guesses that may be far off (a re-localisation after
  // a gap): they first move by the image shift that matches them best on
  // the coarsest level (frontend/shift_search.hpp), searched within
  // search_radius_px (level-0 pixels). True when a shift was found.
  bool track_searched(TrackSet& tracks, const SE3& T_cam_world_pred, int skipped_frames, int search_radius_px);
  // The new frame becomes the kept one.
  void commit();

  // Adds corners of the current frame away from the existing tracks, born
  // at `origin`. True when more corners were found than there were free
  // slots (a capacity reached: the frame counts as degraded).
  bool detect(TrackSet& tracks, const TrackOrigin& origin);

  // The frame's pose by PnP on the tracked landmarks, refined from the
  // prediction (RANSAC only when that fails or keeps less than half the
  // points); tracks whose landmark PnP rejects are dropped (wrong matches
  // or wrong depths). nullopt: tracking is lost.
  std::optional<SE3> locate(TrackSet& tracks, const SE3& T_world_pred, std::uint64_t seed);

  // The pyramid of the frame kept last.
  const ImagePyramid& pyramid() const { return pyramids_[current_pyramid_]; }
  const FrameQuality& quality() const { return quality_; }
  // Frames whose exposure jump was compensated.
  int exposure_compensations() const { return exposure_compensations_; }
  // The corner detector's grid cells at this image size (at most one new corner each).
  int grid_cells() const { return detector_.cells_x() * detector_.cells_y(); }

 private:
  ImagePyramid& spare() { return pyramids_[current_pyramid_ ^ 1]; }
  void compensate_exposure(const ImageView& image);
  void guess_positions(const TrackSet& tracks, const SE3* T_cam_world_pred, int skipped_frames);
  // KLT (and the refinement) from the guesses; drops the tracks it loses.
  void follow(TrackSet& tracks);
  // Out of line so that each is one frame in an instruction profile
  // (bench/callgrind_stages.sh) rather than part of its caller.
  [[gnu::noinline]] void refine_tracked(TrackSet& tracks, int n);
  [[gnu::noinline]] void make_templates(TrackSet& tracks, int n);

  Camera camera_;
  StageTimes* times_ = nullptr;
  bool affine_refinement_ = true;
  ImagePyramid pyramids_[2];
  int current_pyramid_ = 0;
  bool have_previous_ = false;
  CornerDetector detector_;
  KltTracker klt_;
  AffinePatchRefiner refiner_;
  TrackPnp pnp_;
  std::uint32_t next_track_id_ = 0;
  FrameQualityGate gate_;
  FrameQuality quality_;
  FrameVerdict verdict_ = FrameVerdict::kUsable;
  int exposure_compensations_ = 0;
  Image compensated_;  // the exposure-compensated frame, sized in configure()

  std::vector<Vec2f> guess_uv_;
  std::vector<TrackStatus> klt_status_;
  std::vector<std::uint8_t> keep_;
  std::vector<Corner> corners_;
  std::vector<Vec2f> existing_uv_;
};

}  // namespace uno
