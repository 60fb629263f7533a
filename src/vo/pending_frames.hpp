// PendingFrames: frames seen while the two-view initialisation waits for
// parallax. Their poses cannot be known until the first map exists; once it
// does, each is posed by PnP against it from the track positions stored
// here. Capacity-bounded: when full, the oldest frame leaves with the
// rotation-only estimate it has (a static or rotating camera never gives
// parallax, and then "no translation" is the right answer).
#pragma once

#include <cstdint>

#include "uno/se3.hpp"
#include "uno/time.hpp"
#include "vo/observation_ring.hpp"

namespace uno {

constexpr int kMaxPendingFrames = 48;

struct PendingFrame {
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  Mat3 R_ref_cam = Mat3::Identity();  // rotation-only estimate relative to the reference frame
};

using PendingFrames = ObservationRing<PendingFrame, kMaxPendingFrames>;

}  // namespace uno
