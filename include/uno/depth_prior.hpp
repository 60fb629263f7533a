// DepthPrior: the seam through which an affine-invariant depth estimate of
// a keyframe (today a folder of depth maps, later a monocular depth
// network) reaches the back-end. The odometry samples it at the tracked
// pixels of each keyframe; the window bundle adjustment fits and refines a
// per-keyframe map  metric depth = A * prior + B  (UNO.md, "Back-end"), so
// the prior's own units, scale and shift do not matter. A prior whose map is
// the same in every frame can have it held for the run instead
// (OdometryConfig::depth_prior_one_map), which carries the scale.
//
// Ownership: the caller owns the prior and keeps it alive for as long as
// the Odometry it was handed to (Odometry::create takes a non-owning
// pointer; nullptr = no prior, pure triangulation). The odometry calls it
// from its own thread only, so an implementation needs no locking.
//
// Real-time contract: load() runs once per keyframe and depth_at() once
// per track of that keyframe; neither may allocate after the first load
// (buffers sized once) nor throw. load() failures are Status values
// naming what failed (the file, the frame).
#pragma once

#include <optional>
#include <string>

#include "uno/frame.hpp"
#include "uno/result.hpp"

namespace uno {

class DepthPrior {
 public:
  virtual ~DepthPrior() = default;

  // Makes depth_at() answer for `frame` (decodes its depth map, or runs the
  // network on frame.image). The frame's image is only valid during the call.
  virtual Status load(const Frame& frame) = 0;

  // Depth at pixel (u, v) of the frame last loaded (pixel centres at
  // integer coordinates, as everywhere in uno), in the prior's own unknown
  // affine units (> 0); nullopt where it has none (no surface, invalid
  // code, outside the image) or when nothing was loaded.
  virtual std::optional<float> depth_at(float u_px, float v_px) const = 0;

  // One line for the run summary ("none (pure triangulation)", "depth
  // folder /x (189 maps, 16-bit PNG x 0.001)").
  virtual std::string describe() const = 0;
};

}  // namespace uno
