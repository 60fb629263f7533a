// PendingFramePoser: emission of the frames seen while the two-view
// initialisation waits for parallax (vo/pending_frames.hpp). Once the
// first map exists each is posed by PnP against it and emitted in order;
// frames that leave earlier (the ring is full, or the reference faded)
// are emitted with the rotation-only pose they have.
#pragma once

#include <cstdint>

#include "uno/frame.hpp"
#include "uno/result.hpp"
#include "vo/initialiser.hpp"
#include "vo/motion_model.hpp"
#include "vo/pending_frames.hpp"
#include "vo/pose_output.hpp"
#include "vo/track_pnp.hpp"
#include "vo/track_set.hpp"

namespace uno {

class PendingFramePoser {
 public:
  // ransac_seed: OdometryConfig::ransac_seed (PnP's RANSAC draws per frame index).
  Status configure(int max_tracks, const PnpParams& pnp, std::uint64_t ransac_seed);

  void clear() { pending_.clear(); }
  bool full() const { return pending_.full(); }
  // The frame's tracks as they are now, and its rotation against the reference.
  void push(const Frame& frame, const Mat3& R_ref_cam, const TrackSet& tracks);

  // Emits the oldest frames, posed by their rotation, until `keep` remain.
  Status flush(int keep, Initialiser& initialiser, PoseOutput& out);
  // After an initialisation: poses and emits every pending frame, each
  // refined from the one before (the first from the reference), then
  // empties the ring. The motion model's velocity becomes the step from
  // the last of them to the initialisation frame.
  Status pose_all(const TrackSet& tracks, const SE3& T_world_ref, MotionModel& motion, PoseOutput& out);

 private:
  PendingFrames pending_;
  TrackPnp pnp_;
  std::uint64_t ransac_seed_ = 0;
};

}  // namespace uno
