// Initialiser: the two-view (re-)initialisation. It keeps the reference
// frame every track started at, asks the pose expert for the current
// frame's pose against it, and once the expert sees baseline enough,
// triangulates the first map and poses the frame by PnP against it.
//
// Scale: the first initialisation defines the map's unit (its baseline is
// 1). A recovery after tracking was lost takes the old map's scale from the
// depth prior when there is one (DepthPriorFitter::carry_scale); else it
// keeps the speed the camera had before it was lost, so the trajectory stays
// continuous in position and, roughly, in scale (the camera may have sped
// up or slowed down meanwhile). Frames known only by their rotation move on
// at that speed too (pose_by_rotation).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "experts/pose_expert.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"
#include "vo/depth_prior_fitter.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/motion_model.hpp"
#include "vo/track_pnp.hpp"
#include "vo/track_set.hpp"

namespace uno {

class Initialiser {
 public:
  // expert: not owned, must outlive the initialiser; configured here, once.
  Status configure(PoseExpert& expert, const ExpertConfig& expert_config, const PnpParams& pnp);

  // A new reference frame, posed at T_world_ref, whose `tracks` tracks were
  // just detected.
  void start_reference(std::uint64_t frame_index, const SE3& T_world_ref, int tracks);
  // The reference is fading out of view before giving parallax.
  bool reference_fading(int tracks) const;

  // Asks the expert for the current frame's pose against the reference.
  // True when it has baseline enough to initialise from. features: passed
  // to the expert as ExpertInput::features (the MoE expert's encodings).
  bool propose(const TrackSet& tracks, std::uint64_t frame_index, std::uint64_t seed, const void* features = nullptr);
  // Builds the map from the last proposal (the expert's inliers that
  // triangulate well), and poses the frame: the motion model continues
  // from the reference to it, without a velocity yet. False (too few
  // points) leaves the tracks untouched.
  bool initialise_map(TrackSet& tracks, std::uint64_t frame_index, DepthPriorFitter& fitter, MotionModel& motion);

  // Tracking was lost with the camera's last step step_m (world frame).
  void lose(const Vec3& step_m);
  bool recovering() const { return recovering_; }
  void end_recovery() { recovering_ = false; }

  // A frame known only by its rotation against the reference (counted
  // for the summary). Before the first initialisation it stays at the
  // reference's position (there is no scale to move it by); while
  // recovering, it moves on at the speed the camera had when it was lost,
  // so the trajectory does not stop dead for the frames the
  // re-initialisation takes.
  SE3 pose_by_rotation(const Mat3& R_ref_cam, std::uint64_t frame_index);
  // The latest rotation-only estimate against the reference.
  const Mat3& R_ref_cam() const { return last_R_ref_cam_; }

  // The reference as the window's first keyframe, and the tracks'
  // positions there (valid after propose(), for the tracks it saw).
  WindowKeyframe reference_keyframe() const;
  std::span<const Vec2> reference_xy(int n) const { return {ref_xy_.data(), static_cast<std::size_t>(n)}; }
  const SE3& T_world_ref() const { return T_world_ref_; }

  int rotation_only_frames() const { return rotation_only_frames_; }
  int homography_inits() const { return homography_inits_; }

 private:
  int triangulate_inliers(const TrackSet& tracks, const SE3& T_cur_ref_unit);
  double map_scale(std::uint64_t frame_index, int n, DepthPriorFitter& fitter, const SE3& T_cur_ref_unit);
  void place_map(TrackSet& tracks, double scale);

  PoseExpert* expert_ = nullptr;
  PoseHypothesis hypothesis_;  // the last proposal
  TrackPnp pnp_;
  std::vector<Vec2> ref_xy_;
  std::vector<std::uint8_t> inlier_mask_;
  std::vector<std::uint8_t> keep_;  // inliers that triangulate
  std::vector<Vec3> p_ref_unit_;    // their points, reference frame, unit baseline

  std::uint64_t ref_index_ = 0;
  SE3 T_world_ref_;
  int ref_tracks_ = 0;
  Mat3 last_R_ref_cam_ = Mat3::Identity();
  // World-frame translation per frame when tracking was lost (zero before
  // the first initialisation): carried on while lost, and its length sets
  // the re-initialised map's scale.
  Vec3 recovery_velocity_m_ = Vec3::Zero();
  bool recovering_ = false;
  int rotation_only_frames_ = 0;
  int homography_inits_ = 0;
};

}  // namespace uno
