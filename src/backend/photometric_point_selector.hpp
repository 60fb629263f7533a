// Which pixels of a keyframe carry the photometric term: DSO-style, the
// image is cut into a grid of cells sized so that the budget covers it, and
// each cell gives its pixel of largest gradient when that gradient is clear
// of the noise. The grid spreads the points over the image (all of it
// constrains the pose, not just its most textured corner); gradient is
// where a photometric residual has a slope to follow. Integer arithmetic on
// the u8 image: the same pixels on every machine.
#pragma once

#include <span>

#include "uno/image_view.hpp"
#include "uno/se3.hpp"

namespace uno {

// A pixel qualifies when its central-difference gradient (grey levels per
// two pixels, squared and summed over x and y) reaches this: |grad| of
// about 6 grey levels per pixel, well above u8 noise.
constexpr int kMinPointGradient2 = 12 * 12;

// Fills out_px (level-0 pixel centres) with up to out_px.size() pixels, at
// least margin_px from the border, in grid-cell raster order; returns how
// many.
int select_gradient_pixels(const ImageView& image, int margin_px, std::span<Vec2> out_px);

}  // namespace uno
