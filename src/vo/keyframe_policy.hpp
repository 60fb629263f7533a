// KeyframePolicy: which tracked frames become keyframes. A frame is one
// when the tracked landmarks fall below vo_params::kKeyframePointRatio of
// those at the last keyframe, when the tracks run low enough that new
// corners are wanted (new tracks start only at keyframes; "low" against
// what the image's detector grid can hold, not the capacity), or after
// kKeyframeMaxGap frames once the camera has moved since the newest window
// keyframe: a keyframe without baseline pushes an older one, and its
// baseline, out of the fixed-size window.
#pragma once

#include <cstdint>
#include <vector>

#include "uno/se3.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/track_set.hpp"

namespace uno {

class KeyframePolicy {
 public:
  // max_tracks: the track set's capacity; grid_cells: the corner
  // detector's cells at this image size (Tracker::grid_cells).
  void configure(int max_tracks, int grid_cells);

  // For a frame just posed at T_world_cam (its tracks' landmarks updated).
  bool wants_keyframe(const TrackSet& tracks, const KeyframeWindow& window, std::uint64_t frame_index,
                      const SE3& T_world_cam);
  // The frame became a keyframe (or the map was initialised there) with
  // `points` landmarks.
  void mark(std::uint64_t frame_index, int points) {
    last_keyframe_index_ = frame_index;
    points_at_keyframe_ = points;
  }

 private:
  bool moved_since_keyframe(const TrackSet& tracks, const KeyframeWindow& window, const SE3& T_world_cam);

  std::vector<double> depth_scratch_m_;  // landmark depths in the current frame
  int held_tracks_ = 0;                  // the tracks this image can hold, at most the capacity
  int points_at_keyframe_ = 0;
  std::uint64_t last_keyframe_index_ = 0;
};

}  // namespace uno
