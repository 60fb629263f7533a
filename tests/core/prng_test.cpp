// Prng (src/core/prng.hpp): replays are bit-for-bit identical only if the
// generator is, on every platform and standard library.
#include <array>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "core/prng.hpp"

namespace uno {
namespace {

constexpr int kDraws = 100000;

TEST(Prng, SameSeedSameSequence) {
  Prng a(12345);
  Prng b(12345);
  for (int i = 0; i < 1000; ++i) ASSERT_EQ(a.next_u64(), b.next_u64()) << "draw " << i;
}

TEST(Prng, DifferentSeedsDiffer) {
  Prng a(1);
  Prng b(2);
  int equal = 0;
  for (int i = 0; i < 1000; ++i) equal += a.next_u64() == b.next_u64() ? 1 : 0;
  EXPECT_EQ(equal, 0);
}

TEST(Prng, ReseedRestartsTheSequence) {
  Prng prng(99);
  std::array<std::uint64_t, 8> first{};
  for (auto& v : first) v = prng.next_u64();
  prng.reseed(99);
  for (std::uint64_t v : first) EXPECT_EQ(prng.next_u64(), v);
}

// Pinned outputs: if any of these change, every recorded replay and every
// seeded test in the project changes with them. The seed-0 state is
// SplitMix64(0) = e220a8397b1dcdaf 6e789e6aa1b965f4 06c45d188009454f
// f88bb8a8724c81ec (the published reference sequence), then xoshiro256**.
TEST(Prng, FirstOutputsArePinned) {
  const struct {
    std::uint64_t seed;
    std::array<std::uint64_t, 4> outputs;
  } pinned[] = {
      {0, {0x99ec5f36cb75f2b4ULL, 0xbf6e1f784956452aULL, 0x1a5f849d4933e6e0ULL, 0x6aa594f1262d2d2cULL}},
      {1, {0xb3f2af6d0fc710c5ULL, 0x853b559647364ceaULL, 0x92f89756082a4514ULL, 0x642e1c7bc266a3a7ULL}},
      {42, {0x15780b2e0c2ec716ULL, 0x6104d9866d113a7eULL, 0xae17533239e499a1ULL, 0xecb8ad4703b360a1ULL}},
  };
  for (const auto& p : pinned) {
    Prng prng(p.seed);
    for (std::uint64_t expected : p.outputs) EXPECT_EQ(prng.next_u64(), expected) << "seed " << p.seed;
  }
}

TEST(Prng, DerivedDrawsArePinned) {
  Prng ints(7);
  for (std::uint32_t expected : {700u, 278u, 839u, 981u}) EXPECT_EQ(ints.uniform(1000), expected);
  Prng reals(7);
  const double first = reals.uniform01();
  const double second = reals.uniform01();
  EXPECT_EQ(first, 0.7005764821796896);
  EXPECT_EQ(second, 0.27875122947378428);
  EXPECT_EQ(Prng::mix(1, 2), 0xa3efbcce2e044f84ULL);
  EXPECT_EQ(Prng::mix(2, 1), 0x88a32f63162d1170ULL);
}

TEST(Prng, NextU32IsTheHighHalf) {
  Prng a(5);
  Prng b(5);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(a.next_u32(), static_cast<std::uint32_t>(b.next_u64() >> 32));
}

TEST(Prng, UniformStaysBelowItsBound) {
  Prng prng(3);
  for (std::uint32_t bound : {1u, 2u, 3u, 7u, 1000u, 0x80000001u, 0xffffffffu}) {
    std::uint32_t largest = 0;
    for (int i = 0; i < 10000; ++i) {
      const std::uint32_t v = prng.uniform(bound);
      ASSERT_LT(v, bound);
      largest = std::max(largest, v);
    }
    // Small bounds are covered up to their last value.
    if (bound <= 1000u) {
      EXPECT_EQ(largest, bound - 1) << "bound " << bound;
    }
  }
}

// Pearson chi-square over the bins of uniform(bound). With 9 degrees of
// freedom the statistic exceeds 27.9 with probability 0.001; a fixed seed
// makes the check deterministic, the loose bound keeps it meaningful.
TEST(Prng, UniformIsRoughlyUniform) {
  constexpr std::uint32_t kBins = 10;
  constexpr double kChiSquare999 = 27.88;
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    Prng prng(seed);
    std::array<int, kBins> counts{};
    for (int i = 0; i < kDraws; ++i) ++counts[prng.uniform(kBins)];
    const double expected = static_cast<double>(kDraws) / kBins;
    double chi2 = 0.0;
    for (int c : counts) chi2 += (c - expected) * (c - expected) / expected;
    EXPECT_LT(chi2, kChiSquare999) << "seed " << seed;
  }
}

// A bound just above 2^31 is where a plain modulo would be most biased
// (values below 2^32 - bound would come up twice as often).
TEST(Prng, UniformIsUnbiasedForLargeBounds) {
  constexpr std::uint32_t kBound = 0xC0000000u;  // 3 * 2^30
  Prng prng(11);
  int low_third = 0;
  for (int i = 0; i < kDraws; ++i) low_third += prng.uniform(kBound) < kBound / 3 ? 1 : 0;
  // Unbiased: 1/3 (sigma ~0.0015); "x % bound" would give 1/2.
  EXPECT_NEAR(static_cast<double>(low_third) / kDraws, 1.0 / 3.0, 0.01);
}

TEST(Prng, Uniform01IsInTheHalfOpenUnitInterval) {
  Prng prng(17);
  double sum = 0.0;
  double lowest = 1.0;
  double highest = 0.0;
  for (int i = 0; i < kDraws; ++i) {
    const double u = prng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    lowest = std::min(lowest, u);
    highest = std::max(highest, u);
  }
  EXPECT_NEAR(sum / kDraws, 0.5, 0.005);  // sigma of the mean ~0.0009
  EXPECT_LT(lowest, 1e-3);
  EXPECT_GT(highest, 1.0 - 1e-3);
}

}  // namespace
}  // namespace uno
