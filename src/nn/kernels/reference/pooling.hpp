// Max and average pooling over k x k windows, and the global average. Local
// pools keep the input's quantisation, so they need no requantisation: max
// is monotone and the mean of q is q of the mean. The global average
// requantises: a map's mean is usually far narrower than its values.
#pragma once

#include <cstdint>

#include "nn/fixed_point.hpp"
#include "nn/op_params.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::reference {

void max_pool(const Int8In& in, const PoolGeometry& g, const Int8Out& out);
void average_pool(const Int8In& in, const PoolGeometry& g, const Int8Out& out);

// multiplier: input scale / (h * w * output scale); h * w <= kMaxGlobalPoolPixels.
void global_average_pool(const Int8In& in, QuantizedMultiplier multiplier, std::int32_t out_zero_point,
                         const Int8Out& out);

void max_pool_float(const FloatIn& in, const PoolGeometry& g, const FloatOut& out);
void average_pool_float(const FloatIn& in, const PoolGeometry& g, const FloatOut& out);

}  // namespace uno::nn::reference
