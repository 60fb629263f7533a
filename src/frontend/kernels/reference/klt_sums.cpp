// The KLT tracker's per-pixel work (klt_tracker.cpp): the template's rows
// and central differences, and the three-way dot products of its sums.
#include "frontend/kernels/reference/kernel_set.hpp"

namespace uno::frontend_kernels::UNO_KERNEL_SET {
namespace {

// One template row and its central differences over a whole padded row
// (a vector trip count); `keep` is all ones on the patch and 0 on the
// padding columns, which must not enter the sums.
void template_row(const std::int16_t* __restrict up, const std::int16_t* __restrict mid,
                  const std::int16_t* __restrict down, const std::int16_t* __restrict keep, int n,
                  std::int16_t* __restrict t, std::int16_t* __restrict gx, std::int16_t* __restrict gy) {
  for (int col = 0; col < n; ++col) {
    t[col] = static_cast<std::int16_t>(mid[col] & keep[col]);
    gx[col] = static_cast<std::int16_t>((mid[col + 1] - mid[col - 1]) & keep[col]);
    gy[col] = static_cast<std::int16_t>((down[col] - up[col]) & keep[col]);
  }
}

}  // namespace

// Every chunk is a fixed-length vector loop (16-bit multiply-adds into
// int32), n a multiple of kDotChunk (the patch buffers are zero-padded).
Dot3 dot3(const std::int16_t* __restrict a, const std::int16_t* __restrict b, const std::int16_t* __restrict c,
          const std::int16_t* __restrict s, int n) {
  Dot3 total;
  for (int i = 0; i < n; i += kDotChunk) {
    std::int32_t pa = 0, pb = 0, pc = 0;
    for (int k = i; k < i + kDotChunk; ++k) {
      pa += a[k] * s[k];
      pb += b[k] * s[k];
      pc += c[k] * s[k];
    }
    total.a += pa;
    total.b += pb;
    total.c += pc;
  }
  return total;
}

void template_rows(const std::int16_t* ext, int ext_stride, const std::int16_t* keep, int side, int stride,
                   std::int16_t* t, std::int16_t* gx, std::int16_t* gy) {
  for (int row = 0; row < side; ++row) {
    const std::int16_t* up = ext + row * ext_stride + 1;
    const std::int16_t* mid = up + ext_stride;
    const std::int16_t* down = mid + ext_stride;
    const int o = row * stride;
    template_row(up, mid, down, keep, stride, t + o, gx + o, gy + o);
  }
}

}  // namespace uno::frontend_kernels::UNO_KERNEL_SET
