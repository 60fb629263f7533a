// TextureStyle: the knobs of the procedural surface texture of one
// rectangle. Values are physical (metres, grey levels) so that a wall looks
// the same whatever its texel size.
#pragma once

namespace uno::synthetic {

struct TextureStyle {
  double texel_m = 0.02;          // resolution of the stored texture map
  double base_grey = 128.0;       // mean level of the background noise
  double noise_amplitude = 50.0;  // half range of the multi-octave value noise
  double grain_amplitude = 10.0;  // fine noise painted over the shapes too
  double shape_coverage = 0.3;    // area fraction painted per shape size band
  double largest_shape_m = 1.5;   // coarsest band of rectangles and discs
  double smallest_shape_m = 0.04; // finest band (never below a few texels)
  double shade = 1.0;             // illumination baked into the texture
};

}  // namespace uno::synthetic
