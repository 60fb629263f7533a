// AVX2 twin of reference/conv.hpp: the same arguments, the same bits. Each
// output pixel's k x k x in_c window is gathered once as centred int16
// (padding: 0) and dotted with four filters at a time (_mm256_madd_epi16:
// int16 x int16 -> int32 pair sums, exact, no saturation for int8 data);
// the requantisation is the scalar one. Windows longer than kMaxPatch take
// the reference kernel; shorter than a vector (in_c = 1) run the scalar tail
// on the gathered window, still branch-free and faster than the reference.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nn/op_params.hpp"
#include "nn/requantize.hpp"
#include "nn/tensor.hpp"

namespace uno::nn::avx2 {

inline constexpr std::size_t kMaxPatch = 9 * 512;

void conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
            const ChannelRequant& rq, const Int8Out& out);

}  // namespace uno::nn::avx2
