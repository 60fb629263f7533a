#include "nn/kernels/reference/conv.hpp"

#include <cstddef>

namespace uno::nn::reference {
namespace {

// Sum over the kernel window of output (oy, ox) for output channel co;
// taps outside the input are real zeros and contribute nothing.
std::int32_t conv_window(const Int8In& in, const std::int8_t* filter, const ConvGeometry& g, std::int32_t oy,
                         std::int32_t ox) {
  const std::int32_t c = in.shape.c;
  std::int32_t acc = 0;
  for (std::int32_t ky = 0; ky < g.kernel; ++ky) {
    const std::int32_t iy = oy * g.stride - g.pad + ky;
    if (iy < 0 || iy >= in.shape.h) continue;
    for (std::int32_t kx = 0; kx < g.kernel; ++kx) {
      const std::int32_t ix = ox * g.stride - g.pad + kx;
      if (ix < 0 || ix >= in.shape.w) continue;
      const std::int8_t* x = in.data + offset_hwc(in.shape, iy, ix);
      const std::int8_t* w = filter + static_cast<std::size_t>((ky * g.kernel + kx) * c);
      for (std::int32_t ci = 0; ci < c; ++ci) acc += (static_cast<std::int32_t>(x[ci]) - in.zero_point) * w[ci];
    }
  }
  return acc;
}

}  // namespace

void conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
            const ChannelRequant& rq, const Int8Out& out) {
  const auto filter_size = static_cast<std::size_t>(g.kernel * g.kernel * in.shape.c);
  for (std::int32_t oy = 0; oy < out.shape.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.shape.w; ++ox) {
      std::int8_t* y = out.data + offset_hwc(out.shape, oy, ox);
      for (std::int32_t co = 0; co < out.shape.c; ++co) {
        const std::int8_t* filter = weights + static_cast<std::size_t>(co) * filter_size;
        const std::int32_t acc = conv_window(in, filter, g, oy, ox) + (bias != nullptr ? bias[co] : 0);
        y[co] = requantize(acc, rq.multipliers[co], rq.zero_point, rq.range);
      }
    }
  }
}

void conv2d_float(const FloatIn& in, const Weights& w, float input_scale, const ConvGeometry& g, Activation act,
                  const FloatOut& out) {
  const std::int32_t c = in.shape.c;
  const auto filter_size = static_cast<std::size_t>(g.kernel * g.kernel * c);
  for (std::int32_t oy = 0; oy < out.shape.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.shape.w; ++ox) {
      for (std::int32_t co = 0; co < out.shape.c; ++co) {
        const std::int8_t* filter = w.data + static_cast<std::size_t>(co) * filter_size;
        const float scale = w.scales[co];
        double acc = w.bias != nullptr ? static_cast<double>(w.bias[co]) * input_scale * scale : 0.0;
        for (std::int32_t ky = 0; ky < g.kernel; ++ky) {
          const std::int32_t iy = oy * g.stride - g.pad + ky;
          if (iy < 0 || iy >= in.shape.h) continue;
          for (std::int32_t kx = 0; kx < g.kernel; ++kx) {
            const std::int32_t ix = ox * g.stride - g.pad + kx;
            if (ix < 0 || ix >= in.shape.w) continue;
            const float* x = in.data + offset_hwc(in.shape, iy, ix);
            const std::int8_t* f = filter + static_cast<std::size_t>((ky * g.kernel + kx) * c);
            for (std::int32_t ci = 0; ci < c; ++ci) acc += static_cast<double>(x[ci]) * (f[ci] * scale);
          }
        }
        out.data[offset_hwc(out.shape, oy, ox) + static_cast<std::size_t>(co)] =
            apply_activation(static_cast<float>(acc), act);
      }
    }
  }
}

}  // namespace uno::nn::reference
