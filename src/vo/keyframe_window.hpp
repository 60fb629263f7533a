// KeyframeWindow: the keyframes the back-end optimises, oldest first, each
// with its pose and the tracks it observed (ascending ids, normalised
// positions). Tracks are the landmarks' identities: a landmark seen by two
// window keyframes gives the bundle adjustment one constraint per sighting.
// With a depth prior, each observation also carries the prior's value at
// that pixel (the ring's samples, NaN = none) and the keyframe its affine
// map metric depth = A * prior + B, fitted when the keyframe is added and
// refined by every window solve.
#pragma once

#include <cstdint>

#include "uno/se3.hpp"
#include "vo/observation_ring.hpp"

namespace uno {

// Keyframes in the sliding window (the UNO back-end's K).
constexpr int kWindowKeyframes = 7;

struct WindowKeyframe {
  std::uint64_t frame_index = 0;
  SE3 T_world_cam;
  bool has_affine = false;      // the prior was sampled and (A, B) fitted
  double affine_scale = 1.0;    // A, metres per prior unit
  double affine_shift_m = 0.0;  // B
  double prior_sigma_rel = 0.0;  // robust relative scatter of the fit (weighs the prior)
  bool affine_held = false;     // (A, B) is the run's one map: a constant in the BA, not an unknown
};

using KeyframeWindow = ObservationRing<WindowKeyframe, kWindowKeyframes>;

}  // namespace uno
