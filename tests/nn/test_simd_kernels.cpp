// The optimised kernels give the reference kernels' bits, on random inputs,
// weights, zero points and multipliers, for shapes on and off the vector
// width (tails), with padding and stride, and at the saturation limits.
#include <vector>

#include <gtest/gtest.h>

#include "nn/kernels/kernels.hpp"
#include "random_model.hpp"

#if UNO_NN_HAVE_AVX2
#include "nn/kernels/avx2/conv.hpp"
#include "nn/kernels/avx2/correlation.hpp"
#endif

namespace uno::nn {
namespace {

#if UNO_NN_HAVE_AVX2

std::vector<QuantizedMultiplier> random_multipliers(Prng& prng, std::size_t n) {
  std::vector<QuantizedMultiplier> m(n);
  for (auto& v : m) v = quantize_multiplier(std::ldexp(0.5 + prng.uniform01(), -static_cast<int>(prng.uniform(14))));
  return m;
}

TEST(SimdKernels, Avx2ConvMatchesReferenceBitForBit) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
  Prng prng(77);
  for (int trial = 0; trial < 60; ++trial) {
    const std::int32_t k = trial % 3 == 0 ? 1 : 3;
    const std::int32_t cin = 1 + static_cast<std::int32_t>(prng.uniform(40));
    const std::int32_t cout = 1 + static_cast<std::int32_t>(prng.uniform(21));
    const ConvGeometry g{k, 1 + trial % 2, k == 1 ? 0 : static_cast<std::int32_t>(prng.uniform(2))};
    const Shape in_shape{3 + static_cast<std::int32_t>(prng.uniform(9)), 3 + static_cast<std::int32_t>(prng.uniform(9)),
                         cin};
    std::vector<std::int8_t> x(static_cast<std::size_t>(in_shape.elements()));
    std::vector<std::int8_t> w(static_cast<std::size_t>(cout * k * k * cin));
    std::vector<std::int32_t> bias(static_cast<std::size_t>(cout));
    // Some trials at the extremes: all -128 inputs against zero point 127, weights +-127.
    const bool extreme = trial % 5 == 0;
    test::fill_random(x, prng, -128, extreme ? -128 : 127);
    test::fill_random(w, prng, -127, 127);
    for (auto& b : bias) b = static_cast<std::int32_t>(prng.uniform(200001)) - 100000;
    const auto mult = random_multipliers(prng, bias.size());
    const ChannelRequant rq{mult.data(), static_cast<std::int32_t>(prng.uniform(256)) - 128,
                            ActivationRange{trial % 4 == 0 ? -20 : -128, trial % 3 == 0 ? 90 : 127}};
    const Int8In in{x.data(), in_shape, extreme ? 127 : static_cast<std::int32_t>(prng.uniform(256)) - 128};
    const Shape out_shape{(in_shape.h + 2 * g.pad - k) / g.stride + 1, (in_shape.w + 2 * g.pad - k) / g.stride + 1,
                          cout};
    std::vector<std::int8_t> ref(static_cast<std::size_t>(out_shape.elements()));
    std::vector<std::int8_t> simd(ref.size());
    reference::conv2d(in, w.data(), trial % 7 == 0 ? nullptr : bias.data(), g, rq, Int8Out{ref.data(), out_shape});
    avx2::conv2d(in, w.data(), trial % 7 == 0 ? nullptr : bias.data(), g, rq, Int8Out{simd.data(), out_shape});
    ASSERT_EQ(ref, simd) << "trial " << trial << " k " << k << " cin " << cin << " cout " << cout;
  }
}

TEST(SimdKernels, Avx2CorrelationMatchesReferenceBitForBit) {
  if (!__builtin_cpu_supports("avx2")) GTEST_SKIP() << "no AVX2 on this CPU";
  Prng prng(78);
  for (int trial = 0; trial < 40; ++trial) {
    const std::int32_t c = 1 + static_cast<std::int32_t>(prng.uniform(70));
    const Shape shape{2 + static_cast<std::int32_t>(prng.uniform(8)), 2 + static_cast<std::int32_t>(prng.uniform(8)),
                      c};
    const std::int32_t d = static_cast<std::int32_t>(prng.uniform(4));
    std::vector<std::int8_t> a(static_cast<std::size_t>(shape.elements()));
    std::vector<std::int8_t> b(a.size());
    const bool extreme = trial % 5 == 0;
    test::fill_random(a, prng, extreme ? 127 : -128, 127);
    test::fill_random(b, prng, -128, extreme ? -128 : 127);
    const Int8In ia{a.data(), shape, extreme ? -128 : static_cast<std::int32_t>(prng.uniform(256)) - 128};
    const Int8In ib{b.data(), shape, extreme ? 127 : static_cast<std::int32_t>(prng.uniform(256)) - 128};
    const QuantizedMultiplier m = random_multipliers(prng, 1)[0];
    const std::int32_t zp = static_cast<std::int32_t>(prng.uniform(256)) - 128;
    const Shape out_shape{shape.h, shape.w, (2 * d + 1) * (2 * d + 1)};
    std::vector<std::int8_t> ref(static_cast<std::size_t>(out_shape.elements()));
    std::vector<std::int8_t> simd(ref.size());
    reference::correlation(ia, ib, d, m, zp, Int8Out{ref.data(), out_shape});
    avx2::correlation(ia, ib, d, m, zp, Int8Out{simd.data(), out_shape});
    ASSERT_EQ(ref, simd) << "trial " << trial << " c " << c << " d " << d;
  }
}

#endif

// The dispatching kernels are the ones the interpreter calls; on a machine
// without a twin they are the reference, which the layer tests cover.
TEST(SimdKernels, DispatchReportsWhatRuns) {
#if UNO_NN_HAVE_AVX2
  EXPECT_EQ(kernels::simd_kernels_active(), static_cast<bool>(__builtin_cpu_supports("avx2")));
#else
  EXPECT_FALSE(kernels::simd_kernels_active());
#endif
}

}  // namespace
}  // namespace uno::nn
