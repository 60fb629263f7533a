// Procedural texture of one rectangle: smooth multi-octave value noise,
// painted over with random rectangles, rotated bars and discs in several
// size bands (corners at every scale, no periodic structure for a tracker
// to alias on), then a fine grain so that shape interiors are not flat.
// Shape edges are anti-aliased at the texel level (exact area coverage for
// axis-aligned rectangles, a one-texel ramp of the signed distance for the
// others).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/prng.hpp"
#include "synthetic/texture_style.hpp"

namespace uno::synthetic {

// Buffers reused from one rectangle to the next while an atlas is built.
struct SynthesisScratch {
  std::vector<float> field;
  std::vector<float> lattice;
  std::vector<int> column_cell;
  std::vector<float> column_weight;
};

// Writes width x height texels (row-major, texel size style.texel_m) of the
// texture seeded by `seed` into out.
void synthesize_texture(const TextureStyle& style, int width, int height, std::uint64_t seed,
                        SynthesisScratch* scratch, std::uint8_t* out);

// Periodic value noise in [-1, 1] on a size x size grid (size a multiple of
// spacing_texels), added with the given amplitude: the detail tile.
void add_periodic_value_noise(int size, int spacing_texels, float amplitude, Prng* prng, float* field);

}  // namespace uno::synthetic
