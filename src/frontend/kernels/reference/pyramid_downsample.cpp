// The pyramid's downsampling (image_pyramid.hpp): [1 4 6 4 1]^2 / 256 with
// one rounding, every second sample.
#include "frontend/kernels/reference/kernel_set.hpp"

namespace uno::frontend_kernels::UNO_KERNEL_SET {
namespace {

constexpr int kKernelRadius = 2;
constexpr std::uint32_t kKernelShift = 8;
constexpr std::uint32_t kKernelRound = 1u << (kKernelShift - 1);

void vertical_sums(const std::uint8_t* __restrict r2, std::ptrdiff_t s, int begin, int end,
                   std::uint16_t* __restrict sums) {
  for (int x = begin; x <= end; ++x) {
    sums[x] = static_cast<std::uint16_t>(r2[x - 2 * s] + 4 * (r2[x - s] + r2[x + s]) + 6 * r2[x] + r2[x + 2 * s]);
  }
}

void horizontal_decimate(const std::uint16_t* __restrict sums, int width, std::uint8_t* __restrict out) {
  for (int x = 0; x < width; ++x) {
    const std::uint16_t* c = sums + 2 * x;
    const std::uint32_t v = static_cast<std::uint32_t>(c[-2]) + 4u * (c[-1] + c[1]) + 6u * c[0] + c[2];
    out[x] = static_cast<std::uint8_t>((v + kKernelRound) >> kKernelShift);
  }
}

}  // namespace

// The source border replicates its edge, so rows -2, -1, h, h+1 and the
// columns beyond either end read as the clamped image: no branches.
void downsample(const ImageView& src, const ImageView& dst, std::uint8_t* dst_pixels, std::uint16_t* row_sums) {
  std::uint16_t* sums = row_sums + kKernelRadius;
  const int sum_end = 2 * dst.width + kKernelRadius - 1;  // last column the horizontal pass reads
  for (int y = 0; y < dst.height; ++y) {
    vertical_sums(src.row(2 * y), src.stride_bytes, -kKernelRadius, sum_end, sums);
    horizontal_decimate(sums, dst.width, dst_pixels + static_cast<std::ptrdiff_t>(y) * dst.stride_bytes);
  }
}

}  // namespace uno::frontend_kernels::UNO_KERNEL_SET
