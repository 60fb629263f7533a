#include "nn/kernels/reference/resample.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>

namespace uno::nn::reference {
namespace {

template <typename T>
void upsample(const T* in, const Shape& s, T* out) {
  const auto c = static_cast<std::size_t>(s.c);
  const Shape o{2 * s.h, 2 * s.w, s.c};
  for (std::int32_t y = 0; y < o.h; ++y) {
    for (std::int32_t x = 0; x < o.w; ++x) {
      std::memcpy(out + offset_hwc(o, y, x), in + offset_hwc(s, y / 2, x / 2), c * sizeof(T));
    }
  }
}

// Cell i of `cells` over n: [floor(i n / cells), ceil((i + 1) n / cells)).
std::int32_t cell_begin(std::int32_t i, std::int32_t n, std::int32_t cells) { return i * n / cells; }
std::int32_t cell_end(std::int32_t i, std::int32_t n, std::int32_t cells) { return ((i + 1) * n + cells - 1) / cells; }

// finish(output index, sum over the cell, taps) for every cell and channel.
template <typename T, typename Acc, typename Finish>
void grid(const T* in, const Shape& s, const Shape& o, Finish finish) {
  for (std::int32_t oy = 0; oy < o.h; ++oy) {
    const std::int32_t y0 = cell_begin(oy, s.h, o.h);
    const std::int32_t y1 = cell_end(oy, s.h, o.h);
    for (std::int32_t ox = 0; ox < o.w; ++ox) {
      const std::int32_t x0 = cell_begin(ox, s.w, o.w);
      const std::int32_t x1 = cell_end(ox, s.w, o.w);
      for (std::int32_t ch = 0; ch < s.c; ++ch) {
        Acc sum = 0;
        for (std::int32_t y = y0; y < y1; ++y) {
          for (std::int32_t x = x0; x < x1; ++x) sum += in[offset_hwc(s, y, x) + static_cast<std::size_t>(ch)];
        }
        finish(offset_hwc(o, oy, ox) + static_cast<std::size_t>(ch), sum, (y1 - y0) * (x1 - x0));
      }
    }
  }
}

}  // namespace

void upsample2x(const Int8In& in, const Int8Out& out) { upsample(in.data, in.shape, out.data); }

void upsample2x_float(const FloatIn& in, const FloatOut& out) { upsample(in.data, in.shape, out.data); }

void grid_pool(const Int8In& in, const Int8Out& out) {
  grid<std::int8_t, std::int32_t>(in.data, in.shape, out.shape,
                                  [&](std::size_t o, std::int32_t sum, std::int32_t count) {
                                    const std::int32_t q = sum >= 0 ? (sum + count / 2) / count
                                                                    : (sum - count / 2) / count;
                                    out.data[o] = static_cast<std::int8_t>(q);
                                  });
}

void grid_pool_float(const FloatIn& in, const FloatOut& out) {
  grid<float, double>(in.data, in.shape, out.shape, [&](std::size_t o, double sum, std::int32_t count) {
    out.data[o] = static_cast<float>(sum / count);
  });
}

}  // namespace uno::nn::reference
