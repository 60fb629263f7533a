#include "frontend/fixed_point_patch.hpp"

#include <algorithm>
#include <cmath>

namespace uno {
namespace {

// Bilinear blending in 16-bit lanes only (8 per SSE2 vector, 16 per AVX2):
//   horizontal: h = p_left * (128 - fx) + p_right * fx, Q7 grey levels,
//               exact (<= 255 * 128 < 2^16);
//   vertical:   v = floor(h_top * (128 - fy) / 128) + floor(h_bottom * fy / 128),
//               each term the high half of a u16 x u16 product with the
//               weight in Q16 ((128 - fy) << 9 <= 65024 for fy >= 1; fy = 0
//               skips the vertical blend), Q7;
//   value:      (v + 4) >> 3, Q4, round to nearest.
// The two floors make v at most 2/128 grey level below the exact Q14
// bilinear sum, far below the u8 rounding of the images; a flat region
// still samples to itself exactly (h = 128 p, v = p (128 - fy) + p fy).
constexpr int kVerticalWeightShift = 16 - kSubpixelBits;
constexpr int kToValueShift = kSubpixelBits - kPatchValueBits;
constexpr std::uint16_t kToValueRound = 1 << (kToValueShift - 1);

struct BilinearWeights {
  std::uint16_t gx, fx;        // Q7
  std::uint16_t gy_q16, fy_q16;  // Q16, meaningful when fy > 0
  bool vertical;               // fy > 0
};

BilinearWeights weights_for(std::int32_t fx_q7, std::int32_t fy_q7) {
  return {static_cast<std::uint16_t>(kSubpixelOne - fx_q7), static_cast<std::uint16_t>(fx_q7),
          static_cast<std::uint16_t>((kSubpixelOne - fy_q7) << kVerticalWeightShift),
          static_cast<std::uint16_t>(fy_q7 << kVerticalWeightShift), fy_q7 != 0};
}

std::uint16_t blend_columns(const BilinearWeights& w, std::uint8_t left, std::uint8_t right) {
  return static_cast<std::uint16_t>(left * w.gx + right * w.fx);
}

std::uint16_t high_half(std::uint16_t a, std::uint16_t b) {
  return static_cast<std::uint16_t>((static_cast<std::uint32_t>(a) * b) >> 16);
}

std::int16_t to_value(std::uint16_t v_q7) { return static_cast<std::int16_t>((v_q7 + kToValueRound) >> kToValueShift); }

std::int16_t blend(const BilinearWeights& w, std::uint8_t p00, std::uint8_t p01, std::uint8_t p10, std::uint8_t p11) {
  const std::uint16_t top = blend_columns(w, p00, p01);
  if (!w.vertical) return to_value(top);
  return to_value(static_cast<std::uint16_t>(high_half(top, w.gy_q16) + high_half(blend_columns(w, p10, p11), w.fy_q16)));
}

// One output row from two image rows. The first kVectorCols columns run as
// a compile-time-length loop (whole vectors, no epilogue); any remaining
// columns run one by one. __restrict: u8 pointers may alias anything, and
// without it the compiler re-checks overlap with the output every row.
template <int kVectorCols, bool kVertical>
void sample_row(const std::uint8_t* __restrict top, const std::uint8_t* __restrict bottom, const BilinearWeights& w,
                int cols, std::int16_t* __restrict dst) {
  auto one = [&](int col) {
    const std::uint16_t t = blend_columns(w, top[col], top[col + 1]);
    if constexpr (kVertical) {
      const std::uint16_t b = blend_columns(w, bottom[col], bottom[col + 1]);
      dst[col] = to_value(static_cast<std::uint16_t>(high_half(t, w.gy_q16) + high_half(b, w.fy_q16)));
    } else {
      dst[col] = to_value(t);
    }
  };
  for (int col = 0; col < kVectorCols; ++col) one(col);
  for (int col = kVectorCols; col < cols; ++col) one(col);
}

// All four taps of every patch pixel inside the image: no clamping.
template <int kVectorCols>
void sample_inside(const ImageView& image, int x0, int y0, const BilinearWeights& w, int cols, int rows,
                   std::int16_t* out) {
  const std::uint8_t* top = image.row(y0) + x0;
  for (int row = 0; row < rows; ++row, top += image.stride_bytes) {
    if (w.vertical) {
      sample_row<kVectorCols, true>(top, top + image.stride_bytes, w, cols, out + row * cols);
    } else {
      sample_row<kVectorCols, false>(top, top, w, cols, out + row * cols);
    }
  }
}

// Integer position: the bilinear weights are (1, 0, 0, 0), so the sample
// is the pixel itself in Q4 (the same value the general path computes).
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
      dst[col] = blend(w, top[xl], top[xr], bottom[xl], bottom[xr]);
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
  if (w.fx == 0 && !w.vertical) {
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
