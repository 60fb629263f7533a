#include "nn/kernels/reference/depthwise_conv.hpp"

#include <cstddef>

namespace uno::nn::reference {

void depthwise_conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
                      const ChannelRequant& rq, const Int8Out& out) {
  const std::int32_t c = in.shape.c;
  for (std::int32_t oy = 0; oy < out.shape.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.shape.w; ++ox) {
      std::int8_t* y = out.data + offset_hwc(out.shape, oy, ox);
      for (std::int32_t ch = 0; ch < c; ++ch) {
        std::int32_t acc = bias != nullptr ? bias[ch] : 0;
        for (std::int32_t ky = 0; ky < g.kernel; ++ky) {
          const std::int32_t iy = oy * g.stride - g.pad + ky;
          if (iy < 0 || iy >= in.shape.h) continue;
          for (std::int32_t kx = 0; kx < g.kernel; ++kx) {
            const std::int32_t ix = ox * g.stride - g.pad + kx;
            if (ix < 0 || ix >= in.shape.w) continue;
            const std::int32_t x = in.data[offset_hwc(in.shape, iy, ix) + static_cast<std::size_t>(ch)];
            acc += (x - in.zero_point) * weights[static_cast<std::size_t>((ky * g.kernel + kx) * c + ch)];
          }
        }
        y[ch] = requantize(acc, rq.multipliers[ch], rq.zero_point, rq.range);
      }
    }
  }
}

void depthwise_conv2d_float(const FloatIn& in, const Weights& w, float input_scale, const ConvGeometry& g,
                            Activation act, const FloatOut& out) {
  const std::int32_t c = in.shape.c;
  for (std::int32_t oy = 0; oy < out.shape.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.shape.w; ++ox) {
      for (std::int32_t ch = 0; ch < c; ++ch) {
        const float scale = w.scales[ch];
        double acc = w.bias != nullptr ? static_cast<double>(w.bias[ch]) * input_scale * scale : 0.0;
        for (std::int32_t ky = 0; ky < g.kernel; ++ky) {
          const std::int32_t iy = oy * g.stride - g.pad + ky;
          if (iy < 0 || iy >= in.shape.h) continue;
          for (std::int32_t kx = 0; kx < g.kernel; ++kx) {
            const std::int32_t ix = ox * g.stride - g.pad + kx;
            if (ix < 0 || ix >= in.shape.w) continue;
            const float x = in.data[offset_hwc(in.shape, iy, ix) + static_cast<std::size_t>(ch)];
            acc += static_cast<double>(x) * (w.data[static_cast<std::size_t>((ky * g.kernel + kx) * c + ch)] * scale);
          }
        }
        out.data[offset_hwc(out.shape, oy, ox) + static_cast<std::size_t>(ch)] =
            apply_activation(static_cast<float>(acc), act);
      }
    }
  }
}

}  // namespace uno::nn::reference
