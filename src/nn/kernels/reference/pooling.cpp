#include "nn/kernels/reference/pooling.hpp"

#include <cstddef>
#include <cstdint>

namespace uno::nn::reference {
namespace {

// The window of output (oy, ox) clipped to the input: [y0, y1) x [x0, x1).
struct Window {
  std::int32_t y0, y1, x0, x1;
};

Window window_at(const Shape& in, const PoolGeometry& g, std::int32_t oy, std::int32_t ox) {
  Window w{oy * g.stride - g.pad, 0, ox * g.stride - g.pad, 0};
  w.y1 = w.y0 + g.kernel < in.h ? w.y0 + g.kernel : in.h;
  w.x1 = w.x0 + g.kernel < in.w ? w.x0 + g.kernel : in.w;
  if (w.y0 < 0) w.y0 = 0;
  if (w.x0 < 0) w.x0 = 0;
  return w;
}

// Applies reduce(channel, value) over every valid tap, then finish(channel, taps).
template <typename T, typename Reduce, typename Finish>
void pool(const T* data, const Shape& in, const PoolGeometry& g, const Shape& out, Reduce reduce, Finish finish) {
  for (std::int32_t oy = 0; oy < out.h; ++oy) {
    for (std::int32_t ox = 0; ox < out.w; ++ox) {
      const Window win = window_at(in, g, oy, ox);
      const std::size_t o = offset_hwc(out, oy, ox);
      for (std::int32_t ch = 0; ch < in.c; ++ch) {
        for (std::int32_t y = win.y0; y < win.y1; ++y) {
          for (std::int32_t x = win.x0; x < win.x1; ++x)
            reduce(ch, data[offset_hwc(in, y, x) + static_cast<std::size_t>(ch)]);
        }
        finish(o + static_cast<std::size_t>(ch), ch, (win.y1 - win.y0) * (win.x1 - win.x0));
      }
    }
  }
}

// round(sum / count), halves away from zero (count > 0).
std::int32_t rounded_mean(std::int32_t sum, std::int32_t count) {
  return sum >= 0 ? (sum + count / 2) / count : (sum - count / 2) / count;
}

}  // namespace

void max_pool(const Int8In& in, const PoolGeometry& g, const Int8Out& out) {
  std::int32_t best = -128;
  pool(
      in.data, in.shape, g, out.shape, [&](std::int32_t, std::int8_t v) { best = v > best ? v : best; },
      [&](std::size_t o, std::int32_t, std::int32_t) {
        out.data[o] = static_cast<std::int8_t>(best);
        best = -128;
      });
}

void average_pool(const Int8In& in, const PoolGeometry& g, const Int8Out& out) {
  std::int32_t sum = 0;
  pool(
      in.data, in.shape, g, out.shape, [&](std::int32_t, std::int8_t v) { sum += v; },
      [&](std::size_t o, std::int32_t, std::int32_t count) {
        out.data[o] = static_cast<std::int8_t>(rounded_mean(sum, count));
        sum = 0;
      });
}

void global_average_pool(const Int8In& in, QuantizedMultiplier multiplier, std::int32_t out_zero_point,
                         const Int8Out& out) {
  // The sum is shifted up before the multiply so that gemmlowp's first
  // rounding falls below the output LSB (only the final rounding remains);
  // kMaxGlobalPoolPixels keeps 255 * pixels * 2^8 inside int32.
  constexpr int kPreShift = 8;
  const QuantizedMultiplier pre_shifted{multiplier.multiplier, multiplier.shift - kPreShift};
  const auto pixels = static_cast<std::size_t>(in.shape.h) * static_cast<std::size_t>(in.shape.w);
  const auto c = static_cast<std::size_t>(in.shape.c);
  for (std::size_t ch = 0; ch < c; ++ch) {
    std::int32_t sum = 0;
    for (std::size_t p = 0; p < pixels; ++p) sum += static_cast<std::int32_t>(in.data[p * c + ch]) - in.zero_point;
    const std::int64_t v = static_cast<std::int64_t>(
                               multiply_by_quantized_multiplier(sum * (1 << kPreShift), pre_shifted)) +
                           out_zero_point;
    out.data[ch] = static_cast<std::int8_t>(clamp_i32(v, -128, 127));
  }
}

void max_pool_float(const FloatIn& in, const PoolGeometry& g, const FloatOut& out) {
  float best = -3.0e38f;
  pool(
      in.data, in.shape, g, out.shape, [&](std::int32_t, float v) { best = v > best ? v : best; },
      [&](std::size_t o, std::int32_t, std::int32_t) {
        out.data[o] = best;
        best = -3.0e38f;
      });
}

void average_pool_float(const FloatIn& in, const PoolGeometry& g, const FloatOut& out) {
  double sum = 0.0;
  pool(
      in.data, in.shape, g, out.shape, [&](std::int32_t, float v) { sum += v; },
      [&](std::size_t o, std::int32_t, std::int32_t count) {
        out.data[o] = static_cast<float>(sum / count);
        sum = 0.0;
      });
}

}  // namespace uno::nn::reference
