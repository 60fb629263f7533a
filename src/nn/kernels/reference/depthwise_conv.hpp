// Depthwise 2-D convolution, channel multiplier 1: each channel is filtered
// by its own k x k kernel. Weights: [k][k][c], symmetric per channel.
#pragma once

#include <cstdint>

#include "nn/op_params.hpp"
#include "nn/requantize.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::reference {

void depthwise_conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
                      const ChannelRequant& rq, const Int8Out& out);

void depthwise_conv2d_float(const FloatIn& in, const Weights& w, float input_scale, const ConvGeometry& g,
                            Activation act, const FloatOut& out);

}  // namespace uno::nn::reference
