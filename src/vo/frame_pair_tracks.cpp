#include "vo/frame_pair_tracks.hpp"

namespace uno {

void FramePairTracks::configure(int capacity) {
  const auto n = static_cast<std::size_t>(capacity);
  ids_.assign(n, 0);
  xy_.assign(n, Vec2::Zero());
  xy_previous_.assign(n, Vec2::Zero());
  xy_current_.assign(n, Vec2::Zero());
  mask_.assign(n, 0);
  count_ = 0;
  has_previous_ = false;
}

void FramePairTracks::remember(const TrackSet& tracks, std::uint64_t frame_index) {
  count_ = tracks.size();
  for (int i = 0; i < count_; ++i) {
    ids_[static_cast<std::size_t>(i)] = tracks.id(i);
    xy_[static_cast<std::size_t>(i)] = tracks.xy_norm()[static_cast<std::size_t>(i)];
  }
  previous_index_ = frame_index;
  has_previous_ = true;
}

// Both id lists ascend (TrackSet::ids): one merge.
int FramePairTracks::match(const TrackSet& tracks, int max_pairs) {
  int n = 0;
  int p = 0;
  for (int i = 0; i < tracks.size() && p < count_; ++i) {
    while (p < count_ && ids_[static_cast<std::size_t>(p)] < tracks.id(i)) ++p;
    if (p < count_ && ids_[static_cast<std::size_t>(p)] == tracks.id(i)) {
      xy_previous_[static_cast<std::size_t>(n)] = xy_[static_cast<std::size_t>(p)];
      xy_current_[static_cast<std::size_t>(n)] = tracks.xy_norm()[static_cast<std::size_t>(i)];
      ++n;
    }
  }
  if (n <= max_pairs) return n;
  // Every (n / max_pairs)-th pair, in fixed-point steps: deterministic and spread over the image.
  for (int k = 0; k < max_pairs; ++k) {
    const auto from = static_cast<std::size_t>(static_cast<std::int64_t>(k) * n / max_pairs);
    xy_previous_[static_cast<std::size_t>(k)] = xy_previous_[from];
    xy_current_[static_cast<std::size_t>(k)] = xy_current_[from];
  }
  return max_pairs;
}

}  // namespace uno
