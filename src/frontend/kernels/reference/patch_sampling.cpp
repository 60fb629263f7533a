// sample_patch (fixed_point_patch.hpp): bilinear Q7 sampling into Q4 values.
#include "frontend/kernels/reference/kernel_set.hpp"

namespace uno::frontend_kernels::UNO_KERNEL_SET {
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

int clamp_index(int v, int hi) { return v < 0 ? 0 : (v > hi ? hi : v); }

// top * gy + bottom * fy written as top * 2^7 + (bottom - top) * fy: the
// same integer, but with one int16 x int16 product, which compilers
// vectorise as a widening 16-bit multiply instead of emulated 32-bit ones.
std::int16_t blend_rows(const BilinearWeights& w, std::int16_t top, std::int16_t bottom) {
  const auto diff = static_cast<std::int16_t>(bottom - top);  // |diff| <= 255 * 128
  return static_cast<std::int16_t>(((top << kSubpixelBits) + diff * w.fy + kToValueRound) >> kToValueShift);
}

// The horizontal blends of one image row; the first kVectorCols columns as
// a compile-time-length loop (whole vectors, no epilogue). __restrict: u8
// pointers may alias anything.
template <int kVectorCols>
void blend_columns(const std::uint8_t* __restrict src, const BilinearWeights& w, int cols,
                   std::int16_t* __restrict dst) {
  for (int col = 0; col < kVectorCols; ++col) {
    dst[col] = static_cast<std::int16_t>(src[col] * w.gx + src[col + 1] * w.fx);
  }
  for (int col = kVectorCols; col < cols; ++col) {
    dst[col] = static_cast<std::int16_t>(src[col] * w.gx + src[col + 1] * w.fx);
  }
}

template <int kVectorCols>
void blend_two_rows(const std::int16_t* __restrict top, const std::int16_t* __restrict bottom, const BilinearWeights& w,
                    int cols, std::int16_t* __restrict dst) {
  for (int col = 0; col < kVectorCols; ++col) dst[col] = blend_rows(w, top[col], bottom[col]);
  for (int col = kVectorCols; col < cols; ++col) dst[col] = blend_rows(w, top[col], bottom[col]);
}

// Widest patch row sample_inside() blends in its two row buffers.
constexpr int kMaxBlendCols = 4 * kPatchLanes;

// All four taps of every patch pixel inside the image: no clamping. Each
// image row is blended horizontally once and used as the bottom of one
// output row and the top of the next (the same integers as blending it
// twice).
template <int kVectorCols>
void sample_inside(const ImageView& image, int x0, int y0, const BilinearWeights& w, int cols, int rows,
                   std::int16_t* out) {
  std::int16_t rows_h[2][kMaxBlendCols];
  const std::uint8_t* src = image.row(y0) + x0;
  blend_columns<kVectorCols>(src, w, cols, rows_h[0]);
  for (int row = 0; row < rows; ++row) {
    src += image.stride_bytes;
    const std::int16_t* top = rows_h[row & 1];
    std::int16_t* bottom = rows_h[(row + 1) & 1];
    blend_columns<kVectorCols>(src, w, cols, bottom);
    blend_two_rows<kVectorCols>(top, bottom, w, cols, out + row * cols);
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
    const std::uint8_t* top = image.row(clamp_index(y0 + row, max_y));
    const std::uint8_t* bottom = image.row(clamp_index(y0 + row + 1, max_y));
    std::int16_t* dst = out + row * cols;
    for (int col = 0; col < cols; ++col) {
      const int xl = clamp_index(x0 + col, max_x);
      const int xr = clamp_index(x0 + col + 1, max_x);
      const auto t = static_cast<std::int16_t>(top[xl] * w.gx + top[xr] * w.fx);
      const auto b = static_cast<std::int16_t>(bottom[xl] * w.gx + bottom[xr] * w.fx);
      dst[col] = blend_rows(w, t, b);
    }
  }
}

}  // namespace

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
  if (!inside || cols > kMaxBlendCols) {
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

}  // namespace uno::frontend_kernels::UNO_KERNEL_SET
