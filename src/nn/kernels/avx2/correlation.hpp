// AVX2 twin of reference/correlation.hpp: the same arguments, the same bits.
// The pixel of a is centred into int16 once; the b pixels of a displacement
// row are sign-extended, centred and multiplied four at a time in 16-lane
// pair sums (exact: at most 2 * 255^2 per int32 lane step). Maps with more
// than kMaxChannels channels, or fewer than one vector, take the reference.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nn/fixed_point.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::avx2 {

inline constexpr std::size_t kMaxChannels = 1024;

void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out);

}  // namespace uno::nn::avx2
