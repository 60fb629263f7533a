// TrackPnp: PnP of track observations (the tracks' current positions, or
// positions stored with a pending frame) against the landmarks the tracks
// carry now. Owns the PnP solver and the gathered point lists, sized once
// in configure().
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "pose/pnp.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"
#include "vo/track_set.hpp"

namespace uno {

class TrackPnp {
 public:
  Status configure(int max_tracks, const PnpParams& params);

  // Collects (landmark, observation) pairs for the ids (ascending, xy
  // alongside) whose track carries a landmark now; returns their count m.
  int gather(const TrackSet& tracks, std::span<const std::uint32_t> ids, std::span<const Vec2> xy);

  // On the m pairs gathered last.
  PnpResult refine(int m, const SE3& T_cam_world_init) {
    return pnp_.refine(points(m), observations(m), T_cam_world_init, mask(m));
  }
  PnpResult solve(int m, std::uint64_t seed) { return pnp_.solve(points(m), observations(m), seed, mask(m)); }

  // Of the last refine()/solve(): pair k is an inlier; it is track track_of(k).
  bool inlier(int k) const { return inlier_mask_[k] != 0; }
  int track_of(int k) const { return track_[k]; }

 private:
  std::span<const Vec3> points(int m) const { return {p_world_.data(), static_cast<std::size_t>(m)}; }
  std::span<const Vec2> observations(int m) const { return {xy_.data(), static_cast<std::size_t>(m)}; }
  std::span<std::uint8_t> mask(int m) { return {inlier_mask_.data(), static_cast<std::size_t>(m)}; }

  PnpSolver pnp_;
  std::vector<Vec3> p_world_;
  std::vector<Vec2> xy_;
  std::vector<int> track_;
  std::vector<std::uint8_t> inlier_mask_;
};

}  // namespace uno
