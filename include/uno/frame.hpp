// Frame: one image of the stream with its capture time.
#pragma once

#include <cstdint>

#include "uno/image_view.hpp"
#include "uno/time.hpp"

namespace uno {

struct Frame {
  std::uint64_t index = 0;  // 0-based position in the stream
  TimeNs t_ns = 0;          // capture time (dataset clock or CLOCK_MONOTONIC)
  ImageView image;          // 8-bit grey; owned by the source until the next call
};

}  // namespace uno
