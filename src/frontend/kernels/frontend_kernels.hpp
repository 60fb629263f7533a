// The front-end's pixel kernels, one set per instruction set, in TFLite
// Micro's layout:
//   kernels/reference/  portable C++ written for the compiler to vectorise,
//                       built for the target's baseline (SSE2 on x86-64,
//                       NEON on aarch64, VFP only on armhf);
//   kernels/avx2/       the same sources compiled for AVX2 (x86-64);
//   kernels/neon/       the same sources compiled for NEON (armhf).
// Every set is the same source: integer arithmetic, and double arithmetic in
// the source's order (-ffp-contract=off, no reassociation), so every set
// gives the same bits; tests/frontend/test_frontend_kernels.cpp runs each
// set the build has on random and real images and compares every output.
//
// active() picks, once, the widest set that the build has (CMake option
// UNO_SIMD, default ON) and the CPU supports (a run-time check: the
// instruction set may be absent); UNO_FRONTEND_KERNELS=reference in the
// environment forces the portable set (to compare whole runs).
//
// Everything a kernel body uses is included here, before an instruction-set
// file switches its target (kernels/avx2/*.cpp): header inline functions
// then stay baseline code wherever the linker keeps their copy.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "frontend/fixed_point_patch.hpp"
#include "frontend/gradient.hpp"
#include "uno/image_view.hpp"

namespace uno::frontend_kernels {

struct Dot3 {
  std::int64_t a = 0, b = 0, c = 0;
};

// The affine refiner's warp: x' = c + M x (patch-centred x).
struct AffineWarp {
  double m00, m01, m10, m11, cx, cy;
};

// The affine refiner's unknowns (M00, M01, M10, M11, cx, cy, b): its
// Gauss-Newton Hessian is kAffineHessianSide^2.
constexpr int kAffineHessianSide = 7;

// The affine refiner's template (affine_patch_refiner.hpp), row-major
// side x side values and central-difference gradients.
struct AffineTemplateView {
  const float* value;
  const float* gx;
  const float* gy;
  int half;  // side = 2 * half + 1
};

struct KernelSet {
  const char* name;
  // fixed_point_patch.hpp: sample_patch.
  void (*sample_patch)(const ImageView& image, int border_px, const FixedPointUv& top_left, int cols, int rows,
                       std::int16_t* out);
  // (a . s, b . s, c . s); n a multiple of kDotChunk.
  Dot3 (*dot3)(const std::int16_t* a, const std::int16_t* b, const std::int16_t* c, const std::int16_t* s, int n);
  // KLT template rows: from the (side + 2)-row extended patch `ext` (row
  // stride ext_stride), side rows of values and central differences at
  // row stride `stride`, masked by `keep` (one padded row).
  void (*template_rows)(const std::int16_t* ext, int ext_stride, const std::int16_t* keep, int side, int stride,
                        std::int16_t* t, std::int16_t* gx, std::int16_t* gy);
  // image_pyramid.hpp: dst (interior) from src (border replicated),
  // binomial 5x5 and decimation; row_sums: dst.width * 2 + 7 values.
  void (*downsample)(const ImageView& src, const ImageView& dst, std::uint8_t* dst_pixels, std::uint16_t* row_sums);
  // corner_detector.cpp: the Scharr products of one row for [begin, end).
  void (*gradient_products)(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below, int begin,
                            int end, std::int32_t* xx, std::int32_t* xy, std::int32_t* yy);
  // The same plus the vertical [1 4 6 4 1] sums of xx and yy with the four
  // older rows (oldest first): xx0..xx3, yy0..yy3.
  void (*gradient_products_and_vertical)(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                                         int begin, int end, std::int32_t* xx, std::int32_t* xy, std::int32_t* yy,
                                         const std::int32_t* xx0, const std::int32_t* xx1, const std::int32_t* xx2,
                                         const std::int32_t* xx3, const std::int32_t* yy0, const std::int32_t* yy1,
                                         const std::int32_t* yy2, const std::int32_t* yy3, std::int32_t* col_xx,
                                         std::int32_t* col_yy);
  // [1 4 6 4 1] along the row of cxx and cyy, and their minimum, [begin, end).
  void (*binomial_horizontal)(const std::int32_t* cxx, const std::int32_t* cyy, int begin, int end, std::int32_t* sxx,
                              std::int32_t* syy, std::int32_t* bound);
  // The affine refiner's Gauss-Newton gradient sum_x SD(x)^T r(x) (7
  // values: M00, M01, M10, M11, cx, cy, b) over the warped template; the
  // warped patch must be inside the image with its bilinear taps.
  void (*affine_gradient)(const ImageView& image, const AffineTemplateView& t, const AffineWarp& w, double offset,
                          double* g);
  // The template's Gauss-Newton Hessian sum_x SD(x) SD(x)^T (row-major
  // kAffineHessianSide^2, symmetric), SD = d residual / d unknowns at the
  // identity warp; each entry summed in pixel order.
  void (*affine_hessian)(const AffineTemplateView& t, double* h);
};

// Products of two int16 patch quantities (|value| <= 4080 = 255 in Q4) are
// below 2^24, so 64 of them fit int32 exactly; chunks are added in int64.
constexpr int kDotChunk = 64;

// The set the front-end runs (chosen once; thread-safe).
const KernelSet& active();
// Every set this build has that this CPU can run, the reference first.
std::span<const KernelSet* const> available();

namespace reference {
#include "frontend/kernels/kernel_declarations.inc"
}  // namespace reference
namespace avx2 {
#include "frontend/kernels/kernel_declarations.inc"
}  // namespace avx2
namespace neon {
#include "frontend/kernels/kernel_declarations.inc"
}  // namespace neon

}  // namespace uno::frontend_kernels
