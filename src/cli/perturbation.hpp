// Image perturbations for robustness measurements (issue 30): what an
// onboard camera does to frames (motion and defocus blur, sensor noise,
// exposure jumps, black frames, near-uniform frames, frames of pure noise). Shared by `uno
// perturb` and the hard evaluation set (bench/hard_set), so both write the
// same bytes for the same request. Integer arithmetic and the project's own
// generator: the same output on every run and platform.
#pragma once

#include <cstdint>

#include "uno/image.hpp"

namespace uno::perturb {

// Box blur of `length` px (odd) along rows (horizontal) or columns; borders replicate.
void box_blur(Image& image, int length, bool horizontal);
// Separable Gaussian blur (kernel radius ceil(3 sigma), Q12 integer weights).
void gaussian_blur(Image& image, double sigma_px);
// Multiplies every pixel by gain_permille / 1000 (rounded down), saturating at 255.
void apply_gain(Image& image, int gain_permille);
// Adds zero-mean Gaussian noise of sigma_grey grey levels, clamped to [0, 255];
// the draws depend only on seed.
void add_noise(Image& image, double sigma_grey, std::uint64_t seed);
void fill_black(Image& image);
// Replaces every pixel by a uniform draw in [0, 255] (the draws depend only
// on seed): pure noise, the scene gone (interference on an analogue link,
// a sensor read-out fault).
void fill_static(Image& image, std::uint64_t seed);
// A box blur of blur_px then the contrast around the mean cut to
// contrast_percent: a frame that carries almost no texture.
void flatten(Image& image, int blur_px, int contrast_percent);

// px_at_640 scaled to the image width (640 px reference), odd, at least 3.
int scaled_to_width(int px_at_640, int width);

}  // namespace uno::perturb
