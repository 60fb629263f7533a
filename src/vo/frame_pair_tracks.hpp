// FramePairTracks: the correspondences of the previous frame and the
// current one (the tracks both frames saw, matched by id), the MoE's
// frame-to-frame pair while tracking. Buffers sized in configure();
// nothing allocates per frame.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "vo/track_set.hpp"

namespace uno {

class FramePairTracks {
 public:
  void configure(int capacity);
  // The tracks as they are at frame `frame_index`, for the next frame's pair.
  void remember(const TrackSet& tracks, std::uint64_t frame_index);
  // Matches the current tracks with the remembered ones, keeping at most
  // max_pairs spread evenly over them; returns the count.
  int match(const TrackSet& tracks, int max_pairs);

  std::uint64_t previous_index() const { return previous_index_; }
  bool has_previous() const { return has_previous_; }
  void forget() { has_previous_ = false; }
  std::span<const Vec2> xy_previous(int n) const { return {xy_previous_.data(), static_cast<std::size_t>(n)}; }
  std::span<const Vec2> xy_current(int n) const { return {xy_current_.data(), static_cast<std::size_t>(n)}; }
  std::span<std::uint8_t> mask(int n) { return {mask_.data(), static_cast<std::size_t>(n)}; }

 private:
  std::vector<std::uint32_t> ids_;
  std::vector<Vec2> xy_;
  int count_ = 0;
  std::uint64_t previous_index_ = 0;
  bool has_previous_ = false;
  std::vector<Vec2> xy_previous_;
  std::vector<Vec2> xy_current_;
  std::vector<std::uint8_t> mask_;
};

}  // namespace uno
