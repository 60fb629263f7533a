// 2-D convolution (any square kernel, 1x1 and 3x3 in practice) with stride
// and zero padding. Weights: [out_c][k][k][in_c], symmetric per out channel.
#pragma once

#include <cstdint>

#include "nn/op_params.hpp"
#include "nn/requantize.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::reference {

void conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
            const ChannelRequant& rq, const Int8Out& out);

// Float twin: weights dequantised (w * scale), bias * input_scale * scale.
void conv2d_float(const FloatIn& in, const Weights& w, float input_scale, const ConvGeometry& g, Activation act,
                  const FloatOut& out);

}  // namespace uno::nn::reference
