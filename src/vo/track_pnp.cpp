#include "vo/track_pnp.hpp"

namespace uno {

Status TrackPnp::configure(int max_tracks, const PnpParams& params) {
  UNO_TRY(pnp_.configure(max_tracks, params));
  const auto n = static_cast<std::size_t>(max_tracks);
  p_world_.resize(n);
  xy_.resize(n);
  track_.resize(n);
  inlier_mask_.resize(n);
  return ok_status();
}

// Both id lists ascend, so a merge finds the matches.
int TrackPnp::gather(const TrackSet& tracks, std::span<const std::uint32_t> ids, std::span<const Vec2> xy) {
  int m = 0;
  int t = 0;
  const int n = tracks.size();
  for (std::size_t k = 0; k < ids.size(); ++k) {
    while (t < n && tracks.id(t) < ids[k]) ++t;
    if (t == n) break;
    if (tracks.id(t) != ids[k] || !tracks.has_point(t)) continue;
    p_world_[m] = tracks.p_world(t);
    xy_[m] = xy[k];
    track_[m] = t;
    ++m;
  }
  return m;
}

}  // namespace uno
