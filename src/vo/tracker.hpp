// Tracker: the front-end's image side. Per frame it builds the image
// pyramid, follows every track from the previous frame with KLT (and the
// affine patch refinement), and, when asked, detects new corners away from
// the existing tracks; for a tracking frame it finds the pose by PnP on the
// tracked landmarks. Owns the pyramids (this frame's and the last), the
// detector, KLT, the refiner and their buffers, sized in configure().
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "frontend/affine_patch_refiner.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "uno/camera/camera.hpp"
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
  void next_frame(const ImageView& image, TrackSet& tracks, const SE3* T_cam_world_pred);

  // Adds corners of the current frame away from the existing tracks, born
  // at `origin`. True when more corners were found than there were free
  // slots (a capacity reached: the frame counts as degraded).
  bool detect(TrackSet& tracks, const TrackOrigin& origin);

  // The frame's pose by PnP on the tracked landmarks, refined from the
  // prediction (RANSAC only when that fails or keeps less than half the
  // points); tracks whose landmark PnP rejects are dropped (wrong matches
  // or wrong depths). nullopt: tracking is lost.
  std::optional<SE3> locate(TrackSet& tracks, const SE3& T_world_pred, std::uint64_t seed);

  // The pyramid of the frame next_frame() took last.
  const ImagePyramid& pyramid() const { return pyramids_[current_pyramid_]; }

 private:
  void track_features(TrackSet& tracks, const SE3* T_cam_world_pred);
  // Out of line so that each is one frame in an instruction profile
  // (bench/callgrind_stages.sh) rather than part of its caller.
  [[gnu::noinline]] void refine_tracked(TrackSet& tracks, int n);
  [[gnu::noinline]] void make_templates(TrackSet& tracks, int first);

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

  std::vector<Vec2f> guess_uv_;
  std::vector<TrackStatus> klt_status_;
  std::vector<std::uint8_t> keep_;
  std::vector<Corner> corners_;
  std::vector<Vec2f> existing_uv_;
};

}  // namespace uno
