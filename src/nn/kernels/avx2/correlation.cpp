#include "nn/kernels/avx2/correlation.hpp"

#include <immintrin.h>

#include <array>

#include "nn/kernels/avx2/dot.hpp"
#include "nn/kernels/reference/correlation.hpp"

namespace uno::nn::avx2 {
namespace {

// sum a[i] * (b[i] - zero_point), i < n.
std::int32_t dot_centred(const std::int16_t* a, const std::int8_t* b, std::int32_t zero_point, std::size_t n) {
  const __m256i zp = _mm256_set1_epi16(static_cast<std::int16_t>(zero_point));
  __m256i acc = _mm256_setzero_si256();
  std::size_t i = 0;
  for (; i + kLanes16 <= n; i += kLanes16) {
    const __m256i bv = _mm256_sub_epi16(load_i8_as_i16(b + i), zp);
    acc = _mm256_add_epi32(acc, _mm256_madd_epi16(load_i16(a + i), bv));
  }
  std::int32_t sum = horizontal_sum(acc);
  for (; i < n; ++i) sum += static_cast<std::int32_t>(a[i]) * (static_cast<std::int32_t>(b[i]) - zero_point);
  return sum;
}

}  // namespace

void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out) {
  const auto c = static_cast<std::size_t>(a.shape.c);
  if (c > kMaxChannels || c < kLanes16) {
    reference::correlation(a, b, max_displacement, multiplier, out_zero_point, out);
    return;
  }
  const std::int32_t d = max_displacement;
  alignas(32) std::array<std::int16_t, kMaxChannels> centred;
  for (std::int32_t y = 0; y < a.shape.h; ++y) {
    for (std::int32_t x = 0; x < a.shape.w; ++x) {
      const std::int8_t* pa = a.data + offset_hwc(a.shape, y, x);
      for (std::size_t ch = 0; ch < c; ++ch) centred[ch] = static_cast<std::int16_t>(pa[ch] - a.zero_point);
      std::int8_t* po = out.data + offset_hwc(out.shape, y, x);
      for (std::int32_t dy = -d; dy <= d; ++dy) {
        for (std::int32_t dx = -d; dx <= d; ++dx) {
          const std::int32_t by = y + dy;
          const std::int32_t bx = x + dx;
          const bool inside = by >= 0 && by < b.shape.h && bx >= 0 && bx < b.shape.w;
          const std::int32_t acc =
              inside ? dot_centred(centred.data(), b.data + offset_hwc(b.shape, by, bx), b.zero_point, c) : 0;
          const std::int64_t v =
              static_cast<std::int64_t>(multiply_by_quantized_multiplier(acc, multiplier)) + out_zero_point;
          *po++ = static_cast<std::int8_t>(clamp_i32(v, -128, 127));
        }
      }
    }
  }
}

}  // namespace uno::nn::avx2
