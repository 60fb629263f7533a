// Prng: a small, fast, seedable generator (xoshiro256** seeded through
// SplitMix64) whose sequence is identical on every platform and standard
// library. std::mt19937 is portable too, but std::uniform_int_distribution
// is not: its algorithm is implementation-defined, so uno draws its own.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

#include "core/det_math.hpp"

namespace uno {

class Prng {
 public:
  explicit Prng(std::uint64_t seed) { reseed(seed); }

  void reseed(std::uint64_t seed) {
    for (auto& s : s_) s = splitmix64(seed);
  }

  std::uint64_t next_u64() {
    const std::uint64_t result = rotl(s_[1] * 5, 7) * 9;
    const std::uint64_t t = s_[1] << 17;
    s_[2] ^= s_[0];
    s_[3] ^= s_[1];
    s_[1] ^= s_[2];
    s_[0] ^= s_[3];
    s_[2] ^= t;
    s_[3] = rotl(s_[3], 45);
    return result;
  }

  // Uniform integer in [0, bound) by Lemire's multiply-shift with rejection
  // (unbiased, no division on the fast path).
  std::uint32_t uniform(std::uint32_t bound) {
    std::uint64_t m = static_cast<std::uint64_t>(next_u32()) * bound;
    auto low = static_cast<std::uint32_t>(m);
    if (low < bound) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-bound) % bound;
      while (low < threshold) {
        m = static_cast<std::uint64_t>(next_u32()) * bound;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }

  // Uniform double in [0, 1) from the top 53 bits (exact, portable).
  double uniform01() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }

  // Uniform double in [lo, hi).
  double uniform_in(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

  // Standard normal sample by Box-Muller, with det_log / det_cos: the same
  // bits on every platform (std::normal_distribution's are not).
  double gaussian() {
    const double u1 = 1.0 - uniform01();  // (0, 1]: the log stays finite
    const double u2 = uniform01();
    return std::sqrt(-2.0 * det_log(u1)) * det_cos(2.0 * std::numbers::pi * u2);
  }

  std::uint32_t next_u32() { return static_cast<std::uint32_t>(next_u64() >> 32); }

  // Mixes two values into a seed, e.g. (config seed, frame index).
  static std::uint64_t mix(std::uint64_t a, std::uint64_t b) {
    std::uint64_t x = a ^ (b + 0x9e3779b97f4a7c15ULL + (a << 6) + (a >> 2));
    return splitmix64(x);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  static std::uint64_t splitmix64(std::uint64_t& x) {
    std::uint64_t z = (x += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  std::uint64_t s_[4];
};

}  // namespace uno
