// KeyframeWindow: the keyframes the back-end optimises, oldest first, each
// with its pose and the tracks it observed (ascending ids, normalised
// positions). Tracks are the landmarks' identities: a landmark seen by two
// window keyframes gives the bundle adjustment one constraint per sighting.
#pragma once

#include <cstdint>

#include "uno/se3.hpp"
#include "uno/time.hpp"
#include "vo/observation_ring.hpp"

namespace uno {

// Keyframes in the sliding window (the UNO back-end's K).
constexpr int kWindowKeyframes = 7;

struct WindowKeyframe {
  std::uint64_t frame_index = 0;
  TimeNs t_ns = 0;
  SE3 T_world_cam;
};

using KeyframeWindow = ObservationRing<WindowKeyframe, kWindowKeyframes>;

}  // namespace uno
