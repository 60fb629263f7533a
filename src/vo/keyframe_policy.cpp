#include "vo/keyframe_policy.hpp"

#include <algorithm>

#include "core/median.hpp"
#include "vo/vo_params.hpp"

namespace uno {

void KeyframePolicy::configure(int max_tracks, int grid_cells) {
  depth_scratch_m_.resize(static_cast<std::size_t>(max_tracks));
  const int grid_tracks = grid_cells * vo_params::kHeldTracksPerGridCells / vo_params::kGridCellsPerHeldTracks;
  held_tracks_ = std::min(max_tracks, grid_tracks);
}

bool KeyframePolicy::wants_keyframe(const TrackSet& tracks, const KeyframeWindow& window, std::uint64_t frame_index,
                                    const SE3& T_world_cam) {
  if (tracks.points() < vo_params::kKeyframePointRatio * points_at_keyframe_) return true;
  if (frame_index - last_keyframe_index_ >= static_cast<std::uint64_t>(vo_params::kKeyframeMaxGap) &&
      moved_since_keyframe(tracks, window, T_world_cam)) {
    return true;
  }
  return tracks.size() < vo_params::kRedetectRatio * held_tracks_;
}

// Whether the camera centre is at least kKeyframeMinMotionDepthRatio of the
// median landmark depth away from the newest window keyframe's (scale-free:
// the map's unit is arbitrary). True when there is nothing to compare with.
bool KeyframePolicy::moved_since_keyframe(const TrackSet& tracks, const KeyframeWindow& window,
                                          const SE3& T_world_cam) {
  if (window.size() == 0) return true;
  const SE3 T_cam_world = T_world_cam.inverse();
  std::size_t n = 0;
  for (int i = 0; i < tracks.size(); ++i) {
    if (tracks.has_point(i)) depth_scratch_m_[n++] = (T_cam_world * tracks.p_world(i)).z();
  }
  if (n == 0) return true;
  const double median_depth_m = upper_median_in_place(std::span<double>(depth_scratch_m_.data(), n));
  const Vec3 moved_m = T_world_cam.translation() - window.record(window.size() - 1).T_world_cam.translation();
  return moved_m.norm() >= vo_params::kKeyframeMinMotionDepthRatio * median_depth_m;
}

}  // namespace uno
