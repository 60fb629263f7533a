#include "nn/kernels/avx2/conv.hpp"

#include <array>

#include <immintrin.h>

#include "nn/kernels/avx2/dot.hpp"
#include "nn/kernels/reference/conv.hpp"

namespace uno::nn::avx2 {
namespace {

constexpr std::int32_t kFilterBlock = 4;

// The window of output (oy, ox), centred (x - zero point), taps outside the map 0.
void gather_patch(const Int8In& in, const ConvGeometry& g, std::int32_t oy, std::int32_t ox, std::int16_t* patch) {
  const auto c = static_cast<std::size_t>(in.shape.c);
  for (std::int32_t ky = 0; ky < g.kernel; ++ky) {
    const std::int32_t iy = oy * g.stride - g.pad + ky;
    for (std::int32_t kx = 0; kx < g.kernel; ++kx) {
      const std::int32_t ix = ox * g.stride - g.pad + kx;
      std::int16_t* dst = patch + static_cast<std::size_t>(ky * g.kernel + kx) * c;
      const bool inside = iy >= 0 && iy < in.shape.h && ix >= 0 && ix < in.shape.w;
      const std::int8_t* src = inside ? in.data + offset_hwc(in.shape, iy, ix) : nullptr;
      for (std::size_t ci = 0; ci < c; ++ci) {
        dst[ci] = inside ? static_cast<std::int16_t>(src[ci] - in.zero_point) : std::int16_t{0};
      }
    }
  }
}

}  // namespace

void conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
            const ChannelRequant& rq, const Int8Out& out) {
  const auto n = static_cast<std::size_t>(g.kernel * g.kernel * in.shape.c);
  if (n > kMaxPatch) {
    reference::conv2d(in, weights, bias, g, rq, out);
    return;
  }
  alignas(32) std::array<std::int16_t, kMaxPatch> patch;
  const std::int32_t co_blocked = out.shape.c / kFilterBlock * kFilterBlock;
  for (std::int32_t oy = 0; oy < out.shape.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.shape.w; ++ox) {
      gather_patch(in, g, oy, ox, patch.data());
      std::int8_t* y = out.data + offset_hwc(out.shape, oy, ox);
      std::int32_t co = 0;
      for (; co < co_blocked; co += kFilterBlock) {
        std::array<std::int32_t, kFilterBlock> acc;
        dot4_i16_i8(patch.data(), weights + static_cast<std::size_t>(co) * n, n, acc.data());
        for (std::int32_t k = 0; k < kFilterBlock; ++k) {
          const std::int32_t b = bias != nullptr ? bias[co + k] : 0;
          y[co + k] = requantize(acc[static_cast<std::size_t>(k)] + b, rq.multipliers[co + k], rq.zero_point, rq.range);
        }
      }
      for (; co < out.shape.c; ++co) {
        const std::int32_t acc = dot_i16_i8(patch.data(), weights + static_cast<std::size_t>(co) * n, n);
        y[co] = requantize(acc + (bias != nullptr ? bias[co] : 0), rq.multipliers[co], rq.zero_point, rq.range);
      }
    }
  }
}

}  // namespace uno::nn::avx2
