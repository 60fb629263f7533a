// ObjectStream: the random draws of one scene object, independent of every
// other object (see scene_builders.hpp for why).
#pragma once

#include <cstdint>

#include "core/prng.hpp"
#include "synthetic/texture_style.hpp"

namespace uno::synthetic {

// Object ids: a kind in the high bits, an index (and side) below.
inline std::uint64_t object_id(std::uint32_t kind, std::uint32_t index) {
  return (static_cast<std::uint64_t>(kind) << 32) | index;
}

class ObjectStream {
 public:
  ObjectStream(std::uint64_t scene_seed, std::uint64_t id)
      : prng_(Prng::mix(scene_seed, id)), texture_seed_(Prng::mix(scene_seed, ~id)) {}

  double uniform(double lo, double hi) { return lo + (hi - lo) * prng_.uniform01(); }
  bool chance(std::uint32_t percent) { return prng_.uniform(100) < percent; }
  // Seed for the textures of this object's faces (faces add their index).
  std::uint64_t texture_seed() const { return texture_seed_; }

 private:
  Prng prng_;
  std::uint64_t texture_seed_;
};

// A style with the base grey drawn from [grey_lo, grey_hi].
inline TextureStyle surface_style(ObjectStream* rng, double texel_m, double grey_lo, double grey_hi,
                                  double largest_shape_m, double coverage) {
  TextureStyle s;
  s.texel_m = texel_m;
  s.base_grey = rng->uniform(grey_lo, grey_hi);
  s.largest_shape_m = largest_shape_m;
  s.shape_coverage = coverage;
  s.smallest_shape_m = largest_shape_m / 40.0;
  return s;
}

}  // namespace uno::synthetic
