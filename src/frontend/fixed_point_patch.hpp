// Bilinear sampling of image patches in fixed point, the per-pixel core
// of the KLT tracker. Every operation here is integer, so a patch is the
// same bits on every architecture.
//
// Q formats:
//   position   Q7  (1/128 px): a sub-pixel position is quantised once,
//                              round-to-nearest, before any pixel is read;
//   weights    Q14 (1/16384): w00 = (128 - fx) * (128 - fy), ... are exact
//                             products of Q7 fractions and sum to exactly
//                             2^14, so a flat region samples to itself;
//   values     Q4  (1/16 grey level), in [0, 4080]: int16, with headroom
//                  for differences and gradient products in int32.
#pragma once

#include <cstdint>

#include "frontend/frontend_types.hpp"
#include "uno/image_view.hpp"

namespace uno {

constexpr int kSubpixelBits = 7;
constexpr std::int32_t kSubpixelOne = 1 << kSubpixelBits;
constexpr int kBilinearWeightBits = 2 * kSubpixelBits;
constexpr int kPatchValueBits = 4;

// A position quantised to Q7.
struct FixedPointUv {
  std::int32_t u_q7;
  std::int32_t v_q7;
};

// Round-to-nearest Q7 position. The float -> Q7 scaling is exact (power of
// two); callers keep |coordinate| well below 2^16 so the sum is exact too.
FixedPointUv quantize_uv(const Vec2f& uv_px);
Vec2f dequantize_uv(const FixedPointUv& uv);

// Patch rows of the tracker are padded to a multiple of kPatchLanes values
// so that the per-row loops run whole vectors (int16 lanes) with no scalar
// epilogue: 15 px rows become 16. sample_patch() runs the first 16, 32 or
// 48 columns of a row as fixed-length vector loops.
constexpr int kPatchLanes = 16;
constexpr int padded_patch_cols(int cols) { return (cols + kPatchLanes - 1) / kPatchLanes * kPatchLanes; }

// Samples cols x rows values whose top-left sample is at `top_left` into
// out[row * cols + col], in Q4. Pixels outside the image replicate the
// nearest edge pixel. `border_px` says how far outside the view reads are
// valid and already replicate the edge (ImagePyramid levels:
// kPyramidBorderPx); only patches beyond it take the slower clamping path.
void sample_patch(const ImageView& image, int border_px, const FixedPointUv& top_left, int cols, int rows,
                  std::int16_t* out);

}  // namespace uno
