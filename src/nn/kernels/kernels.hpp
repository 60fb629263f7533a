// The kernel set the interpreter calls. Every kernel exists in
// kernels/reference/; an instruction-set folder beside it (same file names)
// overrides one only where it measurably pays (bench/nn), and must give the
// same bits (tests/nn compares them on random inputs). conv2d and
// correlation pick the AVX2 twin at run time when the build has it
// (UNO_NN_HAVE_AVX2) and the CPU supports it.
#pragma once

#include "nn/kernels/reference/concatenation.hpp"
#include "nn/kernels/reference/conv.hpp"
#include "nn/kernels/reference/correlation.hpp"
#include "nn/kernels/reference/depthwise_conv.hpp"
#include "nn/kernels/reference/fully_connected.hpp"
#include "nn/kernels/reference/gru.hpp"
#include "nn/kernels/reference/pooling.hpp"
#include "nn/kernels/reference/resample.hpp"

namespace uno::nn::kernels {

using reference::average_pool;
using reference::concatenation;
using reference::depthwise_conv2d;
using reference::fully_connected;
using reference::global_average_pool;
using reference::grid_pool;
using reference::gru_cell;
using reference::max_pool;
using reference::upsample2x;

void conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
            const ChannelRequant& rq, const Int8Out& out);

void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out);

// Whether conv2d and correlation run an optimised twin on this machine.
bool simd_kernels_active();

}  // namespace uno::nn::kernels
