// Linear (fully connected) layer: the input is flattened (h * w * c values);
// weights [units][inputs], symmetric per row.
#pragma once

#include <cstdint>

#include "nn/op_params.hpp"
#include "nn/requantize.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::reference {

void fully_connected(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ChannelRequant& rq,
                     const Int8Out& out);

void fully_connected_float(const FloatIn& in, const Weights& w, float input_scale, Activation act, const FloatOut& out);

}  // namespace uno::nn::reference
