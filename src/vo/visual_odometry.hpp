// VisualOdometry: the monocular front-end state machine behind the
// Odometry facade.
//
//   initialising --(two views with parallax: geometric expert + triangulation)--> tracking
//   tracking --(PnP on the tracked landmarks fails)--> initialising (recovery)
//
// Tracking is PnP against the landmarks the tracks carry, refined from a
// constant-velocity prediction (RANSAC only when that refinement fails),
// rather than chaining relative poses: PnP keeps one scale for the whole
// map, where chained five-point poses would need their scale re-estimated
// every frame. The geometric expert initialises, recovers, and gives the
// rotation of frames that have no parallax.
//
// Back-end stage: a keyframe's window bundle adjustment is handed to the
// back-end (its own thread from --threads 4 on, else run at once) and
// collected while the next frame is processed: after that frame's pyramid
// and KLT tracking, before its PnP. The keyframe's pose is emitted then,
// refined. The collection point is fixed, so the output is the same at
// every thread count; what the lag changes is only KLT's start guesses for
// the frame after a keyframe (predicted from the unrefined pose).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "frontend/affine_patch_refiner.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "geometry/geometric_expert.hpp"
#include "pipeline/latency_histogram.hpp"
#include "pipeline/stage_worker.hpp"
#include "pose/pnp.hpp"
#include "uno/camera/camera.hpp"
#include "uno/depth_prior.hpp"
#include "uno/frame.hpp"
#include "uno/odometry.hpp"
#include "uno/pose_sink.hpp"
#include "vo/pending_frames.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/track_set.hpp"
#include "vo/window_bundle.hpp"

namespace uno {

class VisualOdometry {
 public:
  // depth_prior: not owned, may be nullptr (no prior); see uno/depth_prior.hpp.
  VisualOdometry(const Camera& camera, DepthPrior* depth_prior) : camera_(camera), depth_prior_(depth_prior) {}
  // thread_hook: see Odometry::create.
  Status configure(const OdometryConfig& config, StageThreadHook* thread_hook = nullptr);
  Status process(const Frame& frame, PoseSink& sink);
  Status finish(PoseSink& sink);

  const OdometryStats& stats() const { return stats_; }
  std::string summary() const;

 private:
  enum class Phase { kWaitingForReference, kInitialising, kTracking };

  void track_features();
  void detect_features(const TrackOrigin& origin);
  Status start_reference(const Frame& frame, const SE3& T_world_cam, PoseSink& sink);
  Status initialise(const Frame& frame, PoseSink& sink);
  bool try_initialise(const Frame& frame, const RelativePose& rel);
  std::optional<double> prior_recovery_scale(const SE3& T_cur_ref_unit);
  int gather_points(std::span<const std::uint32_t> ids, std::span<const Vec2> xy);
  void set_motion(const SE3& T_world_prevprev, const SE3& T_world_prev, std::uint64_t prev_index);
  Status track(const Frame& frame, PoseSink& sink);
  void triangulate_new_points(const SE3& T_world_cam);
  bool is_keyframe(std::uint64_t frame_index, const SE3& T_world_cam);
  bool moved_since_keyframe(const SE3& T_world_cam);
  void start_window();
  Status add_keyframe(const Frame& frame, const SE3& T_world_cam);
  Status collect_bundle(PoseSink& sink);
  Status emit_frame(const Frame& frame, TrackingState state, const SE3& T_world_cam, bool keyframe, PoseSink& sink);
  Status sample_depth_prior(const Frame& frame);
  void fit_depth_prior(const SE3& T_world_cam, WindowKeyframe* keyframe);
  Status pose_pending_frames(PoseSink& sink);
  Status flush_pending(PoseSink& sink, int keep);
  Status emit(std::uint64_t index, TimeNs t_ns, TrackingState state, const SE3& T_world_cam, bool keyframe,
              PoseSink& sink);
  void lose_tracking();
  SE3 rotation_only_pose(const Mat3& R_ref_cam, std::uint64_t frame_index) const;
  std::uint64_t seed(std::uint64_t frame_index) const;
  double px_to_norm(double px) const { return px / camera_.intrinsics().fx; }

  Camera camera_;
  DepthPrior* depth_prior_ = nullptr;
  OdometryConfig config_;
  Phase phase_ = Phase::kWaitingForReference;

  ImagePyramid pyramids_[2];
  int current_pyramid_ = 0;
  bool have_previous_ = false;
  CornerDetector detector_;
  KltTracker klt_;
  AffinePatchRefiner refiner_;
  GeometricExpert expert_;
  PnpSolver pnp_;
  TrackSet tracks_;
  PendingFrames pending_;
  KeyframeWindow window_;
  WindowBundle bundle_;
  // After bundle_: destroyed first, so its thread is joined before the job goes.
  pipeline::StageWorker backend_;
  // The keyframe whose window solve is in flight, emitted when it is collected.
  struct HeldKeyframe {
    std::uint64_t index = 0;
    TimeNs t_ns = 0;
    TrackingState state = TrackingState::kTracking;
    SE3 T_world_cam;
  };
  HeldKeyframe held_keyframe_;
  pipeline::LatencyHistogram backend_solve_;  // per window solve, on whichever thread ran it
  pipeline::LatencyHistogram backend_wait_;   // the front-end waiting to collect a solve
  std::uint32_t next_track_id_ = 0;

  // Scratch buffers, sized once in configure().
  std::vector<Vec2f> guess_uv_;
  std::vector<TrackStatus> klt_status_;
  std::vector<std::uint8_t> keep_;
  std::vector<std::uint8_t> inlier_mask_;
  std::vector<Corner> corners_;
  std::vector<Vec2f> existing_uv_;
  std::vector<Vec2> ref_xy_;
  std::vector<Vec3> pnp_points_;
  std::vector<Vec2> pnp_xy_;
  std::vector<int> pnp_track_;
  std::vector<std::uint32_t> ids_;
  std::vector<float> prior_samples_;  // the depth prior at each track's pixel in the new keyframe
  std::vector<double> depth_scratch_m_;  // landmark depths in the current frame (moved_since_keyframe)
  std::vector<double> fit_prior_;     // (prior, triangulated depth) pairs of the affine fit
  std::vector<double> fit_depth_m_;
  std::vector<int> fit_index_;

  // Reference frame of the current (re-)initialisation.
  std::uint64_t ref_index_ = 0;
  SE3 T_world_ref_;
  int ref_tracks_ = 0;
  Mat3 last_R_ref_cam_ = Mat3::Identity();  // latest rotation-only estimate against the reference
  // World-frame translation per frame when tracking was lost (zero before
  // the first initialisation): carried on while lost, and its length sets
  // the re-initialised map's scale.
  Vec3 recovery_velocity_m_ = Vec3::Zero();
  bool recovering_ = false;

  // Motion model: the last two posed frames.
  SE3 T_world_prev_;
  SE3 T_prev_prevprev_;  // relative motion of the last step, for the constant-velocity prediction
  std::uint64_t prev_index_ = 0;
  bool have_velocity_ = false;

  int points_at_keyframe_ = 0;
  std::uint64_t last_keyframe_index_ = 0;
  std::uint64_t next_emit_index_ = 0;
  OdometryStats stats_;
  int rotation_only_frames_ = 0;
  int homography_inits_ = 0;
  int bundle_solves_ = 0;
  int prior_keyframes_ = 0;  // keyframes whose affine depth map was fitted
  // depth_prior_one_map: the run's map (the first fit since initialisation).
  struct HeldAffineMap {
    double affine_scale;
    double affine_shift_m;
    double prior_sigma_rel;
  };
  std::optional<HeldAffineMap> held_map_;
  // The newest keyframe's affine map when tracking was lost: a depth prior
  // carries the map's scale across the re-initialisation.
  std::optional<HeldAffineMap> recovery_map_;
  int held_map_skipped_ = 0;  // keyframes since initialisation left without a prior
};

}  // namespace uno
