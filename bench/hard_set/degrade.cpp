#include "degrade.hpp"

#include <algorithm>

#include "cli/perturbation.hpp"

namespace uno::hard_set {
namespace {

constexpr int kMotionBlurPx = 15;      // horizontal box length at 640 px: a fast pan in a 1/30 s exposure
constexpr int kLowTextureBlurPx = 21;  // box side at 640 px
constexpr int kLowTextureContrastPercent = 20;
constexpr int kDarkGainPermille = 350;     // an auto-exposure overshoot
constexpr int kBrightGainPermille = 2200;  // saturates the highlights
constexpr int kBlurEvery = 4;              // every 4th frame after the clean start is blurred
constexpr int kCleanStartFifths = 1;

}  // namespace

const char* to_string(Degradation d) {
  switch (d) {
    case Degradation::kNone: return "none";
    case Degradation::kMotionBlur: return "motion_blur";
    case Degradation::kDark: return "dark";
    case Degradation::kBright: return "bright";
    case Degradation::kBlack: return "black";
    case Degradation::kLowTexture: return "low_texture";
  }
  return "unknown";
}

Degradation degradation_of(int index, int count) {
  // Positions in percent of the kept sequence.
  const int p = index * 100 / std::max(1, count);
  if (p < 20 * kCleanStartFifths) return Degradation::kNone;
  if (index == count / 4 || index == count / 2 || index == count / 2 + 1 || index == 3 * count / 4 - 2) {
    return Degradation::kBlack;
  }
  if (p >= 30 && p < 36) return Degradation::kDark;
  if (p >= 55 && p < 60) return Degradation::kBright;
  if (p >= 78 && p < 88) return Degradation::kLowTexture;
  if (index % kBlurEvery == 0) return Degradation::kMotionBlur;
  return Degradation::kNone;
}

void apply(Degradation d, Image& image) {
  const int w = image.width();
  switch (d) {
    case Degradation::kNone: return;
    case Degradation::kMotionBlur: perturb::box_blur(image, perturb::scaled_to_width(kMotionBlurPx, w), true); return;
    case Degradation::kDark: perturb::apply_gain(image, kDarkGainPermille); return;
    case Degradation::kBright: perturb::apply_gain(image, kBrightGainPermille); return;
    case Degradation::kBlack: perturb::fill_black(image); return;
    case Degradation::kLowTexture:
      perturb::flatten(image, perturb::scaled_to_width(kLowTextureBlurPx, w), kLowTextureContrastPercent);
      return;
  }
}

}  // namespace uno::hard_set
