// The kernel set the interpreter calls. Every kernel exists in
// kernels/reference/; an instruction-set folder beside it (same file names)
// overrides one only where it measurably pays, and must give the same bits
// (tests/nn compares them on random inputs).
#pragma once

#include "nn/kernels/reference/concatenation.hpp"
#include "nn/kernels/reference/conv.hpp"
#include "nn/kernels/reference/correlation.hpp"
#include "nn/kernels/reference/depthwise_conv.hpp"
#include "nn/kernels/reference/fully_connected.hpp"
#include "nn/kernels/reference/gru.hpp"
#include "nn/kernels/reference/pooling.hpp"

namespace uno::nn::kernels {

using reference::concatenation;
using reference::conv2d;
using reference::correlation;
using reference::depthwise_conv2d;
using reference::fully_connected;
using reference::global_average_pool;
using reference::gru_cell;
using reference::average_pool;
using reference::max_pool;

}  // namespace uno::nn::kernels
