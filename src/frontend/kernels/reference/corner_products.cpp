// The corner detector's row passes (corner_detector.cpp): Scharr gradient
// products, their vertical and horizontal [1 4 6 4 1] sums.
#include "frontend/kernels/reference/kernel_set.hpp"

namespace uno::frontend_kernels::UNO_KERNEL_SET {
namespace {

// Gradient products are shifted right by this before the window sum, so
// that the weighted sum (weights total 256) of 4080^2 products fits int32
// (corner_detector.hpp: kCornerProductShift).
constexpr int kProductShift = 4;

struct Products {
  std::int32_t xx, xy, yy;
};
Products products_at(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below, int x) {
  const ScharrGradient g = scharr_at(above, row, below, x);
  return {(g.gx * g.gx) >> kProductShift, (g.gx * g.gy) >> kProductShift, (g.gy * g.gy) >> kProductShift};
}

}  // namespace

void gradient_products(const std::uint8_t* __restrict above, const std::uint8_t* __restrict row,
                       const std::uint8_t* __restrict below, int begin, int end, std::int32_t* __restrict xx,
                       std::int32_t* __restrict xy, std::int32_t* __restrict yy) {
  for (int x = begin; x < end; ++x) {
    const Products p = products_at(above, row, below, x);
    xx[x] = p.xx;
    xy[x] = p.xy;
    yy[x] = p.yy;
  }
}

// The same products, plus the vertical [1 4 6 4 1] sums of xx and yy over
// the four older rows (oldest first) and this one: one pass over the row
// instead of a pass per stage. __restrict on every pointer: u8 rows may
// alias anything, and without it the compiler gives up on the alias
// checks instead of vectorising.
void gradient_products_and_vertical(const std::uint8_t* __restrict above, const std::uint8_t* __restrict row,
                                    const std::uint8_t* __restrict below, int begin, int end,
                                    std::int32_t* __restrict xx, std::int32_t* __restrict xy,
                                    std::int32_t* __restrict yy, const std::int32_t* __restrict xx0,
                                    const std::int32_t* __restrict xx1, const std::int32_t* __restrict xx2,
                                    const std::int32_t* __restrict xx3, const std::int32_t* __restrict yy0,
                                    const std::int32_t* __restrict yy1, const std::int32_t* __restrict yy2,
                                    const std::int32_t* __restrict yy3, std::int32_t* __restrict col_xx,
                                    std::int32_t* __restrict col_yy) {
  for (int x = begin; x < end; ++x) {
    const Products p = products_at(above, row, below, x);
    xx[x] = p.xx;
    xy[x] = p.xy;
    yy[x] = p.yy;
    col_xx[x] = xx0[x] + 4 * (xx1[x] + xx3[x]) + 6 * xx2[x] + p.xx;
    col_yy[x] = yy0[x] + 4 * (yy1[x] + yy3[x]) + 6 * yy2[x] + p.yy;
  }
}

void binomial_horizontal(const std::int32_t* __restrict cxx, const std::int32_t* __restrict cyy, int begin, int end,
                         std::int32_t* __restrict sxx, std::int32_t* __restrict syy, std::int32_t* __restrict bound) {
  for (int x = begin; x < end; ++x) {
    const std::int32_t a = cxx[x - 2] + 4 * (cxx[x - 1] + cxx[x + 1]) + 6 * cxx[x] + cxx[x + 2];
    const std::int32_t c = cyy[x - 2] + 4 * (cyy[x - 1] + cyy[x + 1]) + 6 * cyy[x] + cyy[x + 2];
    sxx[x] = a;
    syy[x] = c;
    bound[x] = a < c ? a : c;
  }
}

}  // namespace uno::frontend_kernels::UNO_KERNEL_SET
