#include "frontend/fixed_point_patch.hpp"

#include <algorithm>
#include <cmath>

namespace uno {
namespace {

// Q14 weighted sum of u8 pixels -> Q4 value, round to nearest.
constexpr int kToValueShift = kBilinearWeightBits - kPatchValueBits;
constexpr std::int32_t kToValueRound = 1 << (kToValueShift - 1);

// Separable form of the Q14 weights: (1 - fx, fx) then (1 - fy, fy), each
// in Q7. Horizontal blends of u8 pixels stay below 255 * 128 < 2^15, so
// they are exact in int16 (vectorisable with 16-bit multiplies); the
// vertical blend widens to int32. The sum equals the 2-D Q14 weighted sum
// exactly: (p00 gx + p01 fx) gy + (p10 gx + p11 fx) fy.
struct BilinearWeights {
  std::int16_t gx, fx, gy, fy;
};

BilinearWeights weights_for(std::int32_t fx_q7, std::int32_t fy_q7) {
  return {static_cast<std::int16_t>(kSubpixelOne - fx_q7), static_cast<std::int16_t>(fx_q7),
          static_cast<std::int16_t>(kSubpixelOne - fy_q7), static_cast<std::int16_t>(fy_q7)};
}

// top * gy + bottom * fy written as top * 2^7 + (bottom - top) * fy: the
// same integer, but with one int16 x int16 product, which compilers
// vectorise as a widening 16-bit multiply instead of emulated 32-bit ones.
std::int16_t blend_rows(const BilinearWeights& w, std::int16_t top, std::int16_t bottom) {
  const auto diff = static_cast<std::int16_t>(bottom - top);  // |diff| <= 255 * 128
  return static_cast<std::int16_t>(((top << kSubpixelBits) + diff * w.fy + kToValueRound) >> kToValueShift);
}

// One output row from two image rows. The first kVectorCols columns run as
// a compile-time-length loop (whole vectors, no epilogue); any remaining
// columns run one by one. __restrict: u8 pointers may alias anything, and
// without it the compiler re-checks overlap with the output every row.
template <int kVectorCols>
void sample_row(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom, const BilinearWeights& w,
                int cols, std::int16_t* __restrict dst) {
  for (int col = 0; col < kVectorCols; ++col) {
    const auto t = static_cast<std::int16_t>(top[col] * w.gx + top[col + 1] * w.fx);
    const auto b = static_cast<std::int16_t>(bottom[col] * w.gx + bottom[col + 1] * w.fx);
    dst[col] = blend_rows(w, t, b);
  }
  for (int col = kVectorCols; col < cols; ++col) {
    const auto t = static_cast<std::int16_t>(top[col] * w.gx + top[col + 1] * w.fx);
    const auto b = static_cast<std::int16_t>(bottom[col] * w.gx + bottom[col + 1] * w.fx);
    dst[col] = blend_rows(w, t, b);
  }
}

// All four taps of every patch pixel inside the image: no clamping.
template <int kVectorCols>
void sample_inside(const ImageView& image, int x0, int y0, const BilinearWeights& w, int cols, int rows,
                   std::int16_t* out) {
  const std::uint8_t* top = image.row(y0) + x0;
  for (int row = 0; row < rows; ++row, top += image.stride_bytes) {
    sample_row<kVectorCols>(top, top + image.stride_bytes, w, cols, out + row * cols);
  }
}

// Integer position: the bilinear weights are (1, 0, 0, 0), so the sample
// is the pixel itself in Q4, the same value as the general path
// ((16384 p + 512) >> 10 = 16 p) without the arithmetic.
void copy_inside(const ImageView& image, int x0, int y0, int cols, int rows, std::int16_t* __restrict out) {
  for (int row = 0; row < rows; ++row) {
    const std::uint8_t* __restrict src = image.row(y0 + row) + x0;
    std::int16_t* __restrict dst = out + row * cols;
    for (int col = 0; col < cols; ++col) dst[col] = static_cast<std::int16_t>(src[col] << kPatchValueBits);
  }
}

void sample_clamped(const ImageView& image, int x0, int y0, const BilinearWeights& w, int cols, int rows,
                    std::int16_t* out) {
  const int max_x = image.width - 1;
  const int max_y = image.height - 1;
  for (int row = 0; row < rows; ++row) {
    const std::uint8_t* top = image.row(std::clamp(y0 + row, 0, max_y));
    const std::uint8_t* bottom = image.row(std::clamp(y0 + row + 1, 0, max_y));
    std::int16_t* dst = out + row * cols;
    for (int col = 0; col < cols; ++col) {
      const int xl = std::clamp(x0 + col, 0, max_x);
      const int xr = std::clamp(x0 + col + 1, 0, max_x);
      const auto t = static_cast<std::int16_t>(top[xl] * w.gx + top[xr] * w.fx);
      const auto b = static_cast<std::int16_t>(bottom[xl] * w.gx + bottom[xr] * w.fx);
      dst[col] = blend_rows(w, t, b);
    }
  }
}

}  // namespace

FixedPointUv quantize_uv(const Vec2f& uv_px) {
  const float scale = static_cast<float>(kSubpixelOne);
  return {static_cast<std::int32_t>(std::floor(uv_px.x() * scale + 0.5f)),
          static_cast<std::int32_t>(std::floor(uv_px.y() * scale + 0.5f))};
}

Vec2f dequantize_uv(const FixedPointUv& uv) {
  const float inv_scale = 1.0f / static_cast<float>(kSubpixelOne);
  return {static_cast<float>(uv.u_q7) * inv_scale, static_cast<float>(uv.v_q7) * inv_scale};
}

void sample_patch(const ImageView& image, int border_px, const FixedPointUv& top_left, int cols, int rows,
                  std::int16_t* out) {
  // Arithmetic shift and mask split a negative Q7 value correctly too
  // (floor and non-negative fraction).
  const int x0 = top_left.u_q7 >> kSubpixelBits;
  const int y0 = top_left.v_q7 >> kSubpixelBits;
  const BilinearWeights w = weights_for(top_left.u_q7 & (kSubpixelOne - 1), top_left.v_q7 & (kSubpixelOne - 1));
  // The right/bottom taps of the last column/row are x0 + cols, y0 + rows.
  const bool inside = x0 >= -border_px && y0 >= -border_px && x0 + cols < image.width + border_px &&
                      y0 + rows < image.height + border_px;
  if (!inside) {
    sample_clamped(image, x0, y0, w, cols, rows, out);
    return;
  }
  if (w.fx == 0 && w.fy == 0) {
    copy_inside(image, x0, y0, cols, rows, out);
    return;
  }
  switch (cols / kPatchLanes) {
    case 0: return sample_inside<0>(image, x0, y0, w, cols, rows, out);
    case 1: return sample_inside<kPatchLanes>(image, x0, y0, w, cols, rows, out);
    case 2: return sample_inside<2 * kPatchLanes>(image, x0, y0, w, cols, rows, out);
    default: return sample_inside<3 * kPatchLanes>(image, x0, y0, w, cols, rows, out);
  }
}

}  // namespace uno
