#include "nn/kernels/avx2/correlation.hpp"

#include <array>

#include <immintrin.h>

#include "nn/capacities.hpp"
#include "nn/kernels/avx2/dot.hpp"
#include "nn/kernels/reference/correlation.hpp"

namespace uno::nn::avx2 {
namespace {

constexpr std::size_t kMaxSide = 2 * kMaxDisplacement + 1;

__m256i centred_i16(const std::int8_t* b, __m256i zero_point) {
  return _mm256_sub_epi16(load_i8_as_i16(b), zero_point);
}

// sum a[i] * (b[i] - zero_point), i < n.
std::int32_t dot_centred(const std::int16_t* a, const std::int8_t* b, std::int32_t zero_point, std::size_t n) {
  const __m256i zp = _mm256_set1_epi16(static_cast<std::int16_t>(zero_point));
  __m256i acc = _mm256_setzero_si256();
  std::size_t i = 0;
  for (; i + kLanes16 <= n; i += kLanes16)
    acc = _mm256_add_epi32(acc, _mm256_madd_epi16(load_i16(a + i), centred_i16(b + i, zp)));
  std::int32_t sum = horizontal_sum(acc);
  for (; i < n; ++i) sum += static_cast<std::int32_t>(a[i]) * (static_cast<std::int32_t>(b[i]) - zero_point);
  return sum;
}

// The same for four b pixels n apart (neighbours in x), sharing the loads of
// a and reducing the four sums together.
void dot4_centred(const std::int16_t* a, const std::int8_t* b, std::int32_t zero_point, std::size_t n,
                  std::int32_t* out) {
  const __m256i zp = _mm256_set1_epi16(static_cast<std::int16_t>(zero_point));
  __m256i acc0 = _mm256_setzero_si256();
  __m256i acc1 = _mm256_setzero_si256();
  __m256i acc2 = _mm256_setzero_si256();
  __m256i acc3 = _mm256_setzero_si256();
  std::size_t i = 0;
  for (; i + kLanes16 <= n; i += kLanes16) {
    const __m256i av = load_i16(a + i);
    acc0 = _mm256_add_epi32(acc0, _mm256_madd_epi16(av, centred_i16(b + i, zp)));
    acc1 = _mm256_add_epi32(acc1, _mm256_madd_epi16(av, centred_i16(b + n + i, zp)));
    acc2 = _mm256_add_epi32(acc2, _mm256_madd_epi16(av, centred_i16(b + 2 * n + i, zp)));
    acc3 = _mm256_add_epi32(acc3, _mm256_madd_epi16(av, centred_i16(b + 3 * n + i, zp)));
  }
  const __m256i s = _mm256_hadd_epi32(_mm256_hadd_epi32(acc0, acc1), _mm256_hadd_epi32(acc2, acc3));
  const __m128i sums = _mm_add_epi32(_mm256_castsi256_si128(s), _mm256_extracti128_si256(s, 1));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(out), sums);
  for (; i < n; ++i) {
    for (std::size_t k = 0; k < 4; ++k) out[k] += a[i] * (static_cast<std::int32_t>(b[k * n + i]) - zero_point);
  }
}

// acc[dx + d] for one row of displacements: 0 where b is outside the map.
void row_sums(const std::int16_t* a, const Int8In& b, std::int32_t by, std::int32_t x, std::int32_t d,
              std::int32_t* acc) {
  const auto c = static_cast<std::size_t>(b.shape.c);
  for (std::int32_t k = 0; k <= 2 * d; ++k) acc[k] = 0;
  if (by < 0 || by >= b.shape.h) return;
  const std::int32_t dx0 = -d > -x ? -d : -x;
  const std::int32_t dx1 = d < b.shape.w - 1 - x ? d : b.shape.w - 1 - x;
  std::int32_t dx = dx0;
  for (; dx + 3 <= dx1; dx += 4)
    dot4_centred(a, b.data + offset_hwc(b.shape, by, x + dx), b.zero_point, c, acc + dx + d);
  for (; dx <= dx1; ++dx) acc[dx + d] = dot_centred(a, b.data + offset_hwc(b.shape, by, x + dx), b.zero_point, c);
}

}  // namespace

void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out) {
  const auto c = static_cast<std::size_t>(a.shape.c);
  if (c > kMaxChannels || c < kLanes16 || max_displacement > kMaxDisplacement) {
    reference::correlation(a, b, max_displacement, multiplier, out_zero_point, out);
    return;
  }
  const std::int32_t d = max_displacement;
  alignas(32) std::array<std::int16_t, kMaxChannels> centred;
  std::array<std::int32_t, kMaxSide> acc;
  for (std::int32_t y = 0; y < a.shape.h; ++y) {
    for (std::int32_t x = 0; x < a.shape.w; ++x) {
      const std::int8_t* pa = a.data + offset_hwc(a.shape, y, x);
      for (std::size_t ch = 0; ch < c; ++ch) centred[ch] = static_cast<std::int16_t>(pa[ch] - a.zero_point);
      std::int8_t* po = out.data + offset_hwc(out.shape, y, x);
      for (std::int32_t dy = -d; dy <= d; ++dy) {
        row_sums(centred.data(), b, y + dy, x, d, acc.data());
        for (std::int32_t k = 0; k <= 2 * d; ++k) {
          const std::int64_t v = static_cast<std::int64_t>(
                                     multiply_by_quantized_multiplier(acc[static_cast<std::size_t>(k)], multiplier)) +
                                 out_zero_point;
          *po++ = static_cast<std::int8_t>(clamp_i32(v, -128, 127));
        }
      }
    }
  }
}

}  // namespace uno::nn::avx2
