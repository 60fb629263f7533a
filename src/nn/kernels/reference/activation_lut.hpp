// Sigmoid and tanh by lookup table with linear interpolation, for the GRU.
// Input: Q.12 fixed point (real = x / 4096), saturated to [-8, 8). Output:
// Q0.15 (real = y / 32768). The tables hold 513 samples, one every 1/32 on
// [-8, 8], computed at compile time by our own exp (only IEEE +, *, /), so
// they are the same bits on every platform and no libm is involved.
#pragma once

#include <cstdint>

namespace uno::nn {

inline constexpr int kLutInputFracBits = 12;
inline constexpr int kLutOutputFracBits = 15;
inline constexpr int kLutSegments = 512;  // step (16 / 512) = 1/32 on [-8, 8]

std::int32_t sigmoid_q15(std::int32_t x_q12);
std::int32_t tanh_q15(std::int32_t x_q12);

}  // namespace uno::nn
