// Helpers shared by the synthetic-sequence tests.
#pragma once

#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "uno/image_view.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::test {

// FNV-1a over the pixels (row by row, padding excluded): a 64-bit
// fingerprint to pin rendered frames across platforms.
inline std::uint64_t fnv1a(const ImageView& image) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* row = image.row(y);
    for (int x = 0; x < image.width; ++x) {
      h ^= row[x];
      h *= 0x100000001b3ULL;
    }
  }
  return h;
}

// One default sequence per profile (with depth), created on first use:
// building a scene's textures is the expensive part, so tests share it.
inline SyntheticSequence& default_sequence(MotionProfile profile) {
  static std::map<MotionProfile, std::unique_ptr<SyntheticSequence>> cache;
  auto& slot = cache[profile];
  if (!slot) {
    SyntheticConfig config;
    config.profile = profile;
    config.render_depth = true;
    auto created = SyntheticSequence::create(config);
    EXPECT_TRUE(created.ok()) << (created.ok() ? "" : created.error().message);
    slot = std::move(created.value());
  }
  return *slot;
}

inline constexpr MotionProfile kAllProfiles[] = {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld};

// Bilinear intensity at a sub-pixel position (inside the image).
inline double sample_bilinear(const ImageView& im, double u, double v) {
  const int x = static_cast<int>(std::floor(u)), y = static_cast<int>(std::floor(v));
  const double a = u - x, b = v - y;
  const double top = im.at(x, y) + a * (im.at(x + 1, y) - im.at(x, y));
  const double bottom = im.at(x, y + 1) + a * (im.at(x + 1, y + 1) - im.at(x, y + 1));
  return top + b * (bottom - top);
}

}  // namespace uno::test
