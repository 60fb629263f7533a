#include "vo/pending_frame_poser.hpp"

#include "core/prng.hpp"

namespace uno {

Status PendingFramePoser::configure(int max_tracks, const PnpParams& pnp, std::uint64_t ransac_seed) {
  pending_.configure(max_tracks);
  ransac_seed_ = ransac_seed;
  return pnp_.configure(max_tracks, pnp);
}

void PendingFramePoser::push(const Frame& frame, const Mat3& R_ref_cam, const TrackSet& tracks) {
  PendingFrame pending;
  pending.index = frame.index;
  pending.t_ns = frame.t_ns;
  pending.R_ref_cam = R_ref_cam;
  pending_.push(pending, tracks.ids(), tracks.xy_norm());
}

Status PendingFramePoser::flush(int keep, Initialiser& initialiser, PoseOutput& out) {
  while (pending_.size() > keep) {
    const PendingFrame& f = pending_.record(0);
    UNO_TRY(out.emit_placeholder(f.index, f.t_ns, TrackingState::kInitialising,
                                 initialiser.pose_by_rotation(f.R_ref_cam, f.index)));
    pending_.pop_front();
  }
  return ok_status();
}

Status PendingFramePoser::pose_all(const TrackSet& tracks, const SE3& T_world_ref, MotionModel& motion,
                                   PoseOutput& out) {
  SE3 T_world_last = T_world_ref;
  const SE3 T_world_init = motion.last();
  const std::uint64_t init_index = motion.last_index();
  for (int k = 0; k < pending_.size(); ++k) {
    const PendingFrame& f = pending_.record(k);
    const int m = pnp_.gather(tracks, pending_.ids(k), pending_.xy_norm(k));
    PnpResult r = pnp_.refine(m, T_world_last.inverse());
    if (!r.ok) r = pnp_.solve(m, Prng::mix(ransac_seed_, f.index));
    if (r.ok) {
      const SE3 T_world_cam = r.T_cam_world.inverse();
      UNO_TRY(out.emit(f.index, f.t_ns, TrackingState::kInitialising, T_world_cam, false));
      T_world_last = T_world_cam;
    } else {
      UNO_TRY(out.emit(f.index, f.t_ns, TrackingState::kNoEstimate, SE3(), false));
    }
  }
  pending_.clear();
  motion.reset(T_world_last, T_world_init, init_index);
  return ok_status();
}

}  // namespace uno
