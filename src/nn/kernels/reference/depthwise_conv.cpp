#include "nn/kernels/reference/depthwise_conv.hpp"

#include <array>
#include <cstddef>

namespace uno::nn::reference {

namespace {

// Channels are accumulated side by side in a row (contiguous in the input,
// the weights and the accumulators: the compiler vectorises the inner loop);
// wider maps are processed in chunks of this many channels.
constexpr std::int32_t kChannelChunk = 256;

void depthwise_pixel(const Int8In& in, const std::int8_t* weights, const ConvGeometry& g, std::int32_t oy,
                     std::int32_t ox, std::int32_t ch0, std::int32_t count, std::int32_t* acc) {
  const std::int32_t c = in.shape.c;
  for (std::int32_t ky = 0; ky < g.kernel; ++ky) {
    const std::int32_t iy = oy * g.stride - g.pad + ky;
    if (iy < 0 || iy >= in.shape.h) continue;
    for (std::int32_t kx = 0; kx < g.kernel; ++kx) {
      const std::int32_t ix = ox * g.stride - g.pad + kx;
      if (ix < 0 || ix >= in.shape.w) continue;
      const std::int8_t* x = in.data + offset_hwc(in.shape, iy, ix) + ch0;
      const std::int8_t* w = weights + static_cast<std::size_t>((ky * g.kernel + kx) * c + ch0);
      for (std::int32_t k = 0; k < count; ++k) acc[k] += (static_cast<std::int32_t>(x[k]) - in.zero_point) * w[k];
    }
  }
}

}  // namespace

void depthwise_conv2d(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ConvGeometry& g,
                      const ChannelRequant& rq, const Int8Out& out) {
  std::array<std::int32_t, kChannelChunk> acc;
  for (std::int32_t oy = 0; oy < out.shape.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.shape.w; ++ox) {
      std::int8_t* y = out.data + offset_hwc(out.shape, oy, ox);
      for (std::int32_t ch0 = 0; ch0 < in.shape.c; ch0 += kChannelChunk) {
        const std::int32_t count = in.shape.c - ch0 < kChannelChunk ? in.shape.c - ch0 : kChannelChunk;
        for (std::int32_t k = 0; k < count; ++k) acc[static_cast<std::size_t>(k)] = bias != nullptr ? bias[ch0 + k] : 0;
        depthwise_pixel(in, weights, g, oy, ox, ch0, count, acc.data());
        for (std::int32_t k = 0; k < count; ++k) {
          y[ch0 + k] = requantize(acc[static_cast<std::size_t>(k)], rq.multipliers[ch0 + k], rq.zero_point, rq.range);
        }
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
