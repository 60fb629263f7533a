// The AVX2 sample_patch (reference/patch_sampling.cpp): the KLT's
// iteration patches (16 columns, inside the image, sub-pixel) as one
// 16-lane int16 vector per row, and its templates (17 columns, the patch
// and a gradient column more) as that vector and one scalar column; every
// other patch takes the reference.
// The arithmetic is the reference's integers: horizontal blends exact in
// int16, the vertical blend top * 2^7 + (bottom - top) * fy in int32 (one
// multiply-add of the interleaved pair), round and shift, so the bits are
// the reference's (tests/frontend/test_frontend_kernels.cpp).
#include <immintrin.h>

#include "frontend/kernels/frontend_kernels.hpp"

#pragma GCC target("avx2")

namespace uno::frontend_kernels::avx2 {
namespace {

constexpr int kVectorCols = 16;
constexpr int kToValueShift = kBilinearWeightBits - kPatchValueBits;
constexpr std::int32_t kToValueRound = 1 << (kToValueShift - 1);
constexpr int kPairShift = 16;

// src[col] * gx + src[col + 1] * fx for 16 columns (reads 17 bytes).
__m256i blend_columns(const std::uint8_t* src, __m256i gx, __m256i fx) {
  const __m256i left = _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src)));
  const __m256i right = _mm256_cvtepu8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(src + 1)));
  return _mm256_add_epi16(_mm256_mullo_epi16(left, gx), _mm256_mullo_epi16(right, fx));
}

// ((top << 7) + (bottom - top) * fy + round) >> shift, per lane. unpack
// and pack both work within 128-bit halves, so the lanes come back in order.
__m256i blend_rows(__m256i top, __m256i bottom, __m256i weights, __m256i round) {
  const __m256i diff = _mm256_sub_epi16(bottom, top);
  const __m256i lo = _mm256_madd_epi16(_mm256_unpacklo_epi16(top, diff), weights);
  const __m256i hi = _mm256_madd_epi16(_mm256_unpackhi_epi16(top, diff), weights);
  return _mm256_packs_epi32(_mm256_srai_epi32(_mm256_add_epi32(lo, round), kToValueShift),
                            _mm256_srai_epi32(_mm256_add_epi32(hi, round), kToValueShift));
}

// The reference's arithmetic for the one column beyond the vector.
std::int16_t blend_column(const std::uint8_t* src, std::int32_t fx_q7) {
  return static_cast<std::int16_t>(src[0] * (kSubpixelOne - fx_q7) + src[1] * fx_q7);
}

std::int16_t blend_rows_scalar(std::int16_t top, std::int16_t bottom, std::int32_t fy_q7) {
  const auto diff = static_cast<std::int16_t>(bottom - top);
  return static_cast<std::int16_t>(((top << kSubpixelBits) + diff * fy_q7 + kToValueRound) >> kToValueShift);
}

// cols: kVectorCols, or kVectorCols + 1 (the last column in scalar code;
// its taps end at x0 + 17, inside by the caller's test).
void sample_inside16(const ImageView& image, int x0, int y0, std::int32_t fx_q7, std::int32_t fy_q7, int cols, int rows,
                     std::int16_t* out) {
  const __m256i gx = _mm256_set1_epi16(static_cast<std::int16_t>(kSubpixelOne - fx_q7));
  const __m256i fx = _mm256_set1_epi16(static_cast<std::int16_t>(fx_q7));
  // (top, diff) pairs times (2^7, fy).
  const __m256i weights = _mm256_set1_epi32(static_cast<std::int32_t>(
      (static_cast<std::uint32_t>(fy_q7) << kPairShift) | static_cast<std::uint32_t>(kSubpixelOne)));
  const __m256i round = _mm256_set1_epi32(kToValueRound);
  const bool extra_column = cols > kVectorCols;
  const std::uint8_t* src = image.row(y0) + x0;
  __m256i top = blend_columns(src, gx, fx);
  std::int16_t top_extra = extra_column ? blend_column(src + kVectorCols, fx_q7) : std::int16_t{0};
  for (int row = 0; row < rows; ++row) {
    src += image.stride_bytes;
    const __m256i bottom = blend_columns(src, gx, fx);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + row * cols), blend_rows(top, bottom, weights, round));
    top = bottom;
    if (!extra_column) continue;
    const std::int16_t bottom_extra = blend_column(src + kVectorCols, fx_q7);
    out[row * cols + kVectorCols] = blend_rows_scalar(top_extra, bottom_extra, fy_q7);
    top_extra = bottom_extra;
  }
}

}  // namespace

void sample_patch(const ImageView& image, int border_px, const FixedPointUv& top_left, int cols, int rows,
                  std::int16_t* out) {
  const int x0 = top_left.u_q7 >> kSubpixelBits;
  const int y0 = top_left.v_q7 >> kSubpixelBits;
  const std::int32_t fx_q7 = top_left.u_q7 & (kSubpixelOne - 1);
  const std::int32_t fy_q7 = top_left.v_q7 & (kSubpixelOne - 1);
  // The reference's inside test; its 17-byte row reads end at x0 + cols.
  const bool inside = x0 >= -border_px && y0 >= -border_px && x0 + cols < image.width + border_px &&
                      y0 + rows < image.height + border_px;
  if ((cols != kVectorCols && cols != kVectorCols + 1) || !inside || (fx_q7 == 0 && fy_q7 == 0)) {
    reference::sample_patch(image, border_px, top_left, cols, rows, out);
    return;
  }
  sample_inside16(image, x0, y0, fx_q7, fy_q7, cols, rows, out);
}

}  // namespace uno::frontend_kernels::avx2
