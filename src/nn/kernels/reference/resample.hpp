// Nearest-neighbour 2x upsampling (the depth decoder) and the grid mean over
// rows x cols cells (PyTorch's AdaptiveAvgPool2d: cell i spans
// [floor(i n / cells), ceil((i + 1) n / cells))). Both keep the input's
// quantisation: a copy, and the mean of q is q of the mean (rounded half
// away from zero, as the local average pool).
#pragma once

#include "nn/tensor.hpp"

namespace uno::nn::reference {

void upsample2x(const Int8In& in, const Int8Out& out);
void grid_pool(const Int8In& in, const Int8Out& out);

void upsample2x_float(const FloatIn& in, const FloatOut& out);
void grid_pool_float(const FloatIn& in, const FloatOut& out);

}  // namespace uno::nn::reference
