// Every instruction-set twin of the front-end's pixel kernels
// (src/frontend/kernels) gives the reference set's bits: each kernel runs
// both ways on random images, a smooth synthetic one and (when present) a
// real frame, and every output value is compared. Skipped when the build
// or the CPU has no twin.
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/kernels/frontend_kernels.hpp"
#include "support/test_data.hpp"
#include "synthetic_images.hpp"
#include "uno/tools/image_io.hpp"

namespace uno {
namespace {

namespace fk = frontend_kernels;

constexpr int kLevels = 3;

std::vector<const fk::KernelSet*> twins() {
  std::vector<const fk::KernelSet*> out;
  for (const fk::KernelSet* set : fk::available()) {
    if (set != &fk::reference::kSet) out.push_back(set);
  }
  return out;
}

#define UNO_REQUIRE_TWINS(var)                           \
  const std::vector<const fk::KernelSet*> var = twins(); \
  if (var.empty()) GTEST_SKIP() << "no SIMD kernel set in this build or on this CPU"

Image random_image(int width, int height, std::uint64_t seed) {
  Image image(width, height);
  Prng prng(seed);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.row(y)[x] = static_cast<std::uint8_t>(prng.uniform(256));
  }
  return image;
}

// Random noise (every bit pattern of the arithmetic), smooth texture (the
// gradients of real scenes) and a real frame when the shared data is here.
std::vector<Image> test_images() {
  std::vector<Image> images;
  images.push_back(random_image(97, 83, 1));
  images.push_back(random_image(160, 120, 2));
  const test::SmoothTexture texture(3);
  images.push_back(texture.render(200, 150, 0.3, 0.7));
  const std::filesystem::path drone = test::shared_sequence("dev_drone");
  if (!drone.empty()) {
    Image real;
    if (read_gray_image((drone / "images" / "000000.png").string(), &real).ok()) images.push_back(std::move(real));
  }
  return images;
}

std::vector<std::int16_t> random_values(std::size_t n, int bound, Prng* prng) {
  std::vector<std::int16_t> v(n);
  for (auto& x : v) x = static_cast<std::int16_t>(static_cast<int>(prng->uniform(2 * bound + 1)) - bound);
  return v;
}

TEST(FrontendKernels, SamplePatchMatchesTheReference) {
  UNO_REQUIRE_TWINS(sets);
  Prng prng(11);
  for (const Image& image : test_images()) {
    ImagePyramid pyramid;
    ASSERT_TRUE(pyramid.configure(image.width(), image.height(), 1).ok());
    pyramid.build(image.view());
    const ImageView view = pyramid.level(0);
    for (int trial = 0; trial < 3000; ++trial) {
      constexpr int kSizes[][2] = {{16, 15}, {17, 17}, {32, 31}, {33, 33}, {48, 15}, {5, 7}};
      const int* size = kSizes[trial % 6];
      // Reaching 40 px outside the image: the clamped path too; every
      // eighth position integral (the copy path).
      const int margin_q7 = 40 * kSubpixelOne;
      FixedPointUv at{
          static_cast<std::int32_t>(prng.uniform(static_cast<std::uint32_t>(image.width() * 128 + 2 * margin_q7))) -
              margin_q7,
          static_cast<std::int32_t>(prng.uniform(static_cast<std::uint32_t>(image.height() * 128 + 2 * margin_q7))) -
              margin_q7};
      if (trial % 8 == 0) at = {at.u_q7 & ~(kSubpixelOne - 1), at.v_q7 & ~(kSubpixelOne - 1)};
      const auto n = static_cast<std::size_t>(size[0] * size[1]);
      std::vector<std::int16_t> want(n), got(n);
      fk::reference::kSet.sample_patch(view, kPyramidBorderPx, at, size[0], size[1], want.data());
      for (const fk::KernelSet* set : sets) {
        std::fill(got.begin(), got.end(), std::int16_t{-1});
        set->sample_patch(view, kPyramidBorderPx, at, size[0], size[1], got.data());
        ASSERT_EQ(want, got) << set->name << " at " << at.u_q7 << "," << at.v_q7 << " size " << size[0];
      }
    }
  }
}

TEST(FrontendKernels, KltSumsMatchTheReference) {
  UNO_REQUIRE_TWINS(sets);
  Prng prng(12);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = fk::kDotChunk * (1 + trial % 4);
    const auto a = random_values(static_cast<std::size_t>(n), 4080, &prng);
    const auto b = random_values(static_cast<std::size_t>(n), 4080, &prng);
    const auto c = random_values(static_cast<std::size_t>(n), 4080, &prng);
    const auto s = random_values(static_cast<std::size_t>(n), 4080, &prng);
    const fk::Dot3 want = fk::reference::kSet.dot3(a.data(), b.data(), c.data(), s.data(), n);
    // Patch sides 5..31 with their padded strides, as KltTracker lays them out.
    const int side = 5 + 2 * (trial % 14);
    const int stride = padded_patch_cols(side);
    const int ext_stride = side + 2;
    const auto ext = random_values(static_cast<std::size_t>((side + 2) * ext_stride + stride), 4080, &prng);
    std::vector<std::int16_t> keep(static_cast<std::size_t>(stride), 0);
    std::fill_n(keep.begin(), side, std::int16_t{-1});
    const auto values = static_cast<std::size_t>(side * stride);
    std::vector<std::int16_t> t0(values), gx0(values), gy0(values), t1(values), gx1(values), gy1(values);
    fk::reference::kSet.template_rows(ext.data(), ext_stride, keep.data(), side, stride, t0.data(), gx0.data(),
                                      gy0.data());
    for (const fk::KernelSet* set : sets) {
      const fk::Dot3 got = set->dot3(a.data(), b.data(), c.data(), s.data(), n);
      EXPECT_EQ(want.a, got.a) << set->name;
      EXPECT_EQ(want.b, got.b) << set->name;
      EXPECT_EQ(want.c, got.c) << set->name;
      set->template_rows(ext.data(), ext_stride, keep.data(), side, stride, t1.data(), gx1.data(), gy1.data());
      ASSERT_EQ(t0, t1) << set->name;
      ASSERT_EQ(gx0, gx1) << set->name;
      ASSERT_EQ(gy0, gy1) << set->name;
    }
  }
}

TEST(FrontendKernels, DownsampleMatchesTheReference) {
  UNO_REQUIRE_TWINS(sets);
  for (const Image& image : test_images()) {
    ImagePyramid pyramid;
    ASSERT_TRUE(pyramid.configure(image.width(), image.height(), kLevels).ok());
    pyramid.build(image.view());
    for (int l = 1; l < kLevels; ++l) {
      const ImageView src = pyramid.level(l - 1);
      const ImageView dst = pyramid.level(l);
      const auto pixels = static_cast<std::size_t>(dst.stride_bytes) * static_cast<std::size_t>(dst.height);
      std::vector<std::uint8_t> want(pixels, 0), got(pixels, 0);
      std::vector<std::uint16_t> sums(static_cast<std::size_t>(src.width + 7));
      fk::reference::kSet.downsample(src, dst, want.data(), sums.data());
      for (const fk::KernelSet* set : sets) {
        std::fill(got.begin(), got.end(), std::uint8_t{0});
        set->downsample(src, dst, got.data(), sums.data());
        ASSERT_EQ(want, got) << set->name << " level " << l;
      }
    }
  }
}

TEST(FrontendKernels, CornerProductsMatchTheReference) {
  UNO_REQUIRE_TWINS(sets);
  Prng prng(13);
  for (const Image& image : test_images()) {
    const int w = image.width();
    const auto row = static_cast<std::size_t>(w);
    std::vector<std::vector<std::int32_t>> older(8);
    for (auto& r : older) {
      r.resize(row);
      for (auto& v : r) v = static_cast<std::int32_t>(prng.uniform(1u << 20));
    }
    const auto run = [&](const fk::KernelSet& set, int y, std::vector<std::vector<std::int32_t>>* out) {
      out->assign(8, std::vector<std::int32_t>(row, 7));
      auto& o = *out;
      const std::uint8_t* above = image.view().row(y - 1);
      const std::uint8_t* centre = image.view().row(y);
      const std::uint8_t* below = image.view().row(y + 1);
      set.gradient_products(above, centre, below, 1, w - 1, o[0].data(), o[1].data(), o[2].data());
      set.gradient_products_and_vertical(above, centre, below, 1, w - 1, o[3].data(), o[4].data(), o[5].data(),
                                         older[0].data(), older[1].data(), older[2].data(), older[3].data(),
                                         older[4].data(), older[5].data(), older[6].data(), older[7].data(),
                                         o[6].data(), o[7].data());
      std::vector<std::int32_t> sxx(row, 7), syy(row, 7), bound(row, 7);
      set.binomial_horizontal(o[6].data(), o[7].data(), 3, w - 3, sxx.data(), syy.data(), bound.data());
      o.push_back(sxx);
      o.push_back(syy);
      o.push_back(bound);
    };
    for (int y = 1; y + 1 < image.height(); y += 7) {
      std::vector<std::vector<std::int32_t>> want, got;
      run(fk::reference::kSet, y, &want);
      for (const fk::KernelSet* set : sets) {
        run(*set, y, &got);
        ASSERT_EQ(want, got) << set->name << " row " << y;
      }
    }
  }
}

TEST(FrontendKernels, AffineGradientMatchesTheReferenceBitForBit) {
  UNO_REQUIRE_TWINS(sets);
  Prng prng(14);
  constexpr int kHalf = 7;
  constexpr int kPixels = (2 * kHalf + 1) * (2 * kHalf + 1);
  for (const Image& image : test_images()) {
    for (int trial = 0; trial < 300; ++trial) {
      std::vector<float> value(kPixels), gx(kPixels), gy(kPixels);
      for (int k = 0; k < kPixels; ++k) {
        value[static_cast<std::size_t>(k)] = static_cast<float>(prng.uniform(256));
        gx[static_cast<std::size_t>(k)] = static_cast<float>(prng.uniform_in(-128.0, 128.0));
        gy[static_cast<std::size_t>(k)] = static_cast<float>(prng.uniform_in(-128.0, 128.0));
      }
      // A warp near the identity whose patch stays inside the image.
      const fk::AffineWarp warp{1.0 + prng.uniform_in(-0.3, 0.3),
                                prng.uniform_in(-0.3, 0.3),
                                prng.uniform_in(-0.3, 0.3),
                                1.0 + prng.uniform_in(-0.3, 0.3),
                                prng.uniform_in(12.0, image.width() - 13.0),
                                prng.uniform_in(12.0, image.height() - 13.0)};
      const double offset = prng.uniform_in(-20.0, 20.0);
      const fk::AffineTemplateView t{value.data(), gx.data(), gy.data(), kHalf};
      double want[7], got[7];
      fk::reference::kSet.affine_gradient(image.view(), t, warp, offset, want);
      for (const fk::KernelSet* set : sets) {
        set->affine_gradient(image.view(), t, warp, offset, got);
        ASSERT_EQ(0, std::memcmp(want, got, sizeof want)) << set->name << " trial " << trial;
      }
    }
  }
}

// Random non-integral gradients: the sums round, so a set that summed in
// another order would differ in the last bits.
TEST(FrontendKernels, AffineHessianMatchesTheReference) {
  UNO_REQUIRE_TWINS(sets);
  Prng prng(17);
  constexpr int kHalf = 7;
  constexpr int kPixels = (2 * kHalf + 1) * (2 * kHalf + 1);
  constexpr int kEntries = fk::kAffineHessianSide * fk::kAffineHessianSide;
  for (int trial = 0; trial < 300; ++trial) {
    std::vector<float> value(kPixels, 0.0f), gx(kPixels), gy(kPixels);
    for (int k = 0; k < kPixels; ++k) {
      gx[static_cast<std::size_t>(k)] = static_cast<float>(prng.uniform_in(-128.0, 128.0));
      gy[static_cast<std::size_t>(k)] = static_cast<float>(prng.uniform_in(-128.0, 128.0));
    }
    const fk::AffineTemplateView t{value.data(), gx.data(), gy.data(), kHalf};
    double want[kEntries], got[kEntries];
    fk::reference::kSet.affine_hessian(t, want);
    for (int i = 0; i < fk::kAffineHessianSide; ++i) {
      for (int j = 0; j < i; ++j) ASSERT_EQ(want[i * fk::kAffineHessianSide + j], want[j * fk::kAffineHessianSide + i]);
    }
    for (const fk::KernelSet* set : sets) {
      set->affine_hessian(t, got);
      ASSERT_EQ(0, std::memcmp(want, got, sizeof want)) << set->name << " trial " << trial;
    }
  }
}

TEST(FrontendKernels, TheActiveSetIsAvailable) {
  const fk::KernelSet& active = fk::active();
  bool found = false;
  for (const fk::KernelSet* set : fk::available()) found = found || set == &active;
  EXPECT_TRUE(found) << active.name;
  EXPECT_EQ(fk::available().front(), &fk::reference::kSet);
}

}  // namespace
}  // namespace uno
