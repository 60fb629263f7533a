// The soak's tracking losses: `frames` black frames at the end of every
// `every` frames (a lens covered, a camera that delivers nothing usable),
// at the same frames in every run. The scene moves on behind them, so the
// odometry comes back to a camera that is elsewhere: it must bridge the gap,
// re-localise or re-initialise, and track again before the next blackout.
#pragma once

#include <cstdint>

namespace uno::soak {

struct BlackoutSchedule {
  int every = 0;   // frames per period; 0: no blackouts
  int frames = 0;  // black frames closing each period

  bool enabled() const { return every > 0 && frames > 0; }
  bool valid() const { return !enabled() || frames < every; }
  // Frame k is black: the last `frames` of its period.
  bool covers(std::uint64_t k) const {
    return enabled() && k % static_cast<std::uint64_t>(every) >= static_cast<std::uint64_t>(every - frames);
  }
  // Frames in blackouts among the first n.
  std::uint64_t black_frames(std::uint64_t n) const {
    if (!enabled()) return 0;
    const auto period = static_cast<std::uint64_t>(every);
    const auto first_black = static_cast<std::uint64_t>(every - frames);
    const std::uint64_t tail = n % period;
    return (n / period) * static_cast<std::uint64_t>(frames) + (tail > first_black ? tail - first_black : 0);
  }
};

}  // namespace uno::soak
