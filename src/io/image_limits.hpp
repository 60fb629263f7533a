// Bounds on decoded images, checked on the header before anything is
// allocated, so that a corrupt header cannot ask for gigabytes.
#pragma once

namespace uno::io {

// Larger than any camera an onboard computer runs VO on (16 k x 16 k).
constexpr int kMaxImageSidePx = 16384;

inline bool image_size_supported(long width, long height) {
  return width > 0 && height > 0 && width <= kMaxImageSidePx && height <= kMaxImageSidePx;
}

}  // namespace uno::io
