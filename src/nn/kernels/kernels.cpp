#include "nn/kernels/kernels.hpp"

#if UNO_NN_HAVE_AVX2
#include "nn/kernels/avx2/conv.hpp"
#include "nn/kernels/avx2/correlation.hpp"
#endif

namespace uno::nn::kernels {

bool simd_kernels_active() {
#if UNO_NN_HAVE_AVX2
  // Checked once (a function-local static: no heap, thread-safe).
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

void conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
            const ChannelRequant& rq, const Int8Out& out) {
#if UNO_NN_HAVE_AVX2
  if (simd_kernels_active()) return avx2::conv2d(in, weights, bias, g, rq, out);
#endif
  reference::conv2d(in, weights, bias, g, rq, out);
}

void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out) {
#if UNO_NN_HAVE_AVX2
  if (simd_kernels_active()) return avx2::correlation(a, b, max_displacement, multiplier, out_zero_point, out);
#endif
  reference::correlation(a, b, max_displacement, multiplier, out_zero_point, out);
}

}  // namespace uno::nn::kernels
