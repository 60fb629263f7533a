// Random vectors drawn in a fixed order. The order in which a function's
// arguments are evaluated is unspecified in C++, and GCC's differs between
// x86-64 and aarch64: Vec2(prng.gaussian(), prng.gaussian()) swaps x and y
// on the other architecture, and from there the whole scene is another
// one. Every test scene draws its vectors through these, one statement per
// component. (Braced initialisers are ordered; parentheses are not.)
#pragma once

#include "core/prng.hpp"
#include "uno/se3.hpp"

namespace uno::test {

inline Vec2 uniform_vec2(Prng& prng, double lo, double hi) {
  const double x = prng.uniform_in(lo, hi);
  const double y = prng.uniform_in(lo, hi);
  return Vec2(x, y);
}

// Each component in its own [lo_i, hi_i).
inline Vec3 uniform_vec3(Prng& prng, const Vec3& lo, const Vec3& hi) {
  const double x = prng.uniform_in(lo.x(), hi.x());
  const double y = prng.uniform_in(lo.y(), hi.y());
  const double z = prng.uniform_in(lo.z(), hi.z());
  return Vec3(x, y, z);
}

inline Vec3 uniform_vec3(Prng& prng, double lo, double hi) { return uniform_vec3(prng, Vec3::Constant(lo), Vec3::Constant(hi)); }

inline Vec2 gaussian_vec2(Prng& prng) {
  const double x = prng.gaussian();
  const double y = prng.gaussian();
  return Vec2(x, y);
}

inline Vec3 gaussian_vec3(Prng& prng) {
  const double x = prng.gaussian();
  const double y = prng.gaussian();
  const double z = prng.gaussian();
  return Vec3(x, y, z);
}

}  // namespace uno::test
