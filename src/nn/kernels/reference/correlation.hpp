// Local correlation of two feature maps of one shape: for every pixel and
// every displacement (dx, dy) in [-d, d]^2, the mean over channels of
// a(y, x) * b(y + dy, x + dx); b outside the map is real zero. Output:
// h x w x (2d + 1)^2, channel (dy + d) * (2d + 1) + (dx + d).
#pragma once

#include <cstdint>

#include "nn/fixed_point.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::reference {

// multiplier: scale_a * scale_b / (channels * scale_out).
void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out);

void correlation_float(const FloatIn& a, const FloatIn& b, std::int32_t max_displacement, const FloatOut& out);

}  // namespace uno::nn::reference
