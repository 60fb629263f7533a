#include "nn/kernels/reference/correlation.hpp"

#include <cstddef>

namespace uno::nn::reference {

void correlation(const Int8In& a, const Int8In& b, std::int32_t max_displacement, QuantizedMultiplier multiplier,
                 std::int32_t out_zero_point, const Int8Out& out) {
  const std::int32_t d = max_displacement;
  const std::int32_t c = a.shape.c;
  for (std::int32_t y = 0; y < a.shape.h; ++y) {
    for (std::int32_t x = 0; x < a.shape.w; ++x) {
      const std::int8_t* pa = a.data + offset_hwc(a.shape, y, x);
      std::int8_t* po = out.data + offset_hwc(out.shape, y, x);
      for (std::int32_t dy = -d; dy <= d; ++dy) {
        for (std::int32_t dx = -d; dx <= d; ++dx) {
          const std::int32_t by = y + dy;
          const std::int32_t bx = x + dx;
          std::int32_t acc = 0;
          if (by >= 0 && by < b.shape.h && bx >= 0 && bx < b.shape.w) {
            const std::int8_t* pb = b.data + offset_hwc(b.shape, by, bx);
            for (std::int32_t ch = 0; ch < c; ++ch) {
              acc += (static_cast<std::int32_t>(pa[ch]) - a.zero_point) *
                     (static_cast<std::int32_t>(pb[ch]) - b.zero_point);
            }
          }
          const std::int64_t v = static_cast<std::int64_t>(multiply_by_quantized_multiplier(acc, multiplier)) +
                                 out_zero_point;
          *po++ = static_cast<std::int8_t>(clamp_i32(v, -128, 127));
        }
      }
    }
  }
}

void correlation_float(const FloatIn& a, const FloatIn& b, std::int32_t max_displacement, const FloatOut& out) {
  const std::int32_t d = max_displacement;
  const std::int32_t c = a.shape.c;
  for (std::int32_t y = 0; y < a.shape.h; ++y) {
    for (std::int32_t x = 0; x < a.shape.w; ++x) {
      const float* pa = a.data + offset_hwc(a.shape, y, x);
      float* po = out.data + offset_hwc(out.shape, y, x);
      for (std::int32_t dy = -d; dy <= d; ++dy) {
        for (std::int32_t dx = -d; dx <= d; ++dx) {
          const std::int32_t by = y + dy;
          const std::int32_t bx = x + dx;
          double acc = 0.0;
          if (by >= 0 && by < b.shape.h && bx >= 0 && bx < b.shape.w) {
            const float* pb = b.data + offset_hwc(b.shape, by, bx);
            for (std::int32_t ch = 0; ch < c; ++ch) acc += static_cast<double>(pa[ch]) * pb[ch];
          }
          *po++ = static_cast<float>(acc / c);
        }
      }
    }
  }
}

}  // namespace uno::nn::reference
