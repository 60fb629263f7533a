// Exact integer dot products with AVX2 (header for the avx2 kernels only:
// it must be compiled with -mavx2). Sums of int32 are order-independent, so
// these give the reference loops' bits.
#pragma once

#include <cstddef>
#include <cstdint>

#include <immintrin.h>

namespace uno::nn::avx2 {

inline constexpr std::size_t kLanes16 = 16;

inline std::int32_t horizontal_sum(__m256i v) {
  const __m128i s = _mm_add_epi32(_mm256_castsi256_si128(v), _mm256_extracti128_si256(v, 1));
  const __m128i s2 = _mm_add_epi32(s, _mm_shuffle_epi32(s, 0x4e));
  return _mm_cvtsi128_si32(_mm_add_epi32(s2, _mm_shuffle_epi32(s2, 0xb1)));
}

// 16 int8 weights, sign-extended to int16.
inline __m256i load_i8_as_i16(const std::int8_t* p) {
  return _mm256_cvtepi8_epi16(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

inline __m256i load_i16(const std::int16_t* p) { return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)); }

// sum a[i] * w[i], i < n.
inline std::int32_t dot_i16_i8(const std::int16_t* a, const std::int8_t* w, std::size_t n) {
  __m256i acc = _mm256_setzero_si256();
  std::size_t i = 0;
  for (; i + kLanes16 <= n; i += kLanes16)
    acc = _mm256_add_epi32(acc, _mm256_madd_epi16(load_i16(a + i), load_i8_as_i16(w + i)));
  std::int32_t sum = horizontal_sum(acc);
  for (; i < n; ++i) sum += static_cast<std::int32_t>(a[i]) * w[i];
  return sum;
}

// Four rows of w (n apart) against one a: each a vector is loaded once.
inline void dot4_i16_i8(const std::int16_t* a, const std::int8_t* w, std::size_t n, std::int32_t* out) {
  __m256i acc0 = _mm256_setzero_si256();
  __m256i acc1 = _mm256_setzero_si256();
  __m256i acc2 = _mm256_setzero_si256();
  __m256i acc3 = _mm256_setzero_si256();
  std::size_t i = 0;
  for (; i + kLanes16 <= n; i += kLanes16) {
    const __m256i av = load_i16(a + i);
    acc0 = _mm256_add_epi32(acc0, _mm256_madd_epi16(av, load_i8_as_i16(w + i)));
    acc1 = _mm256_add_epi32(acc1, _mm256_madd_epi16(av, load_i8_as_i16(w + n + i)));
    acc2 = _mm256_add_epi32(acc2, _mm256_madd_epi16(av, load_i8_as_i16(w + 2 * n + i)));
    acc3 = _mm256_add_epi32(acc3, _mm256_madd_epi16(av, load_i8_as_i16(w + 3 * n + i)));
  }
  out[0] = horizontal_sum(acc0);
  out[1] = horizontal_sum(acc1);
  out[2] = horizontal_sum(acc2);
  out[3] = horizontal_sum(acc3);
  for (; i < n; ++i) {
    const std::int32_t v = a[i];
    for (std::size_t k = 0; k < 4; ++k) out[k] += v * w[k * n + i];
  }
}

}  // namespace uno::nn::avx2
