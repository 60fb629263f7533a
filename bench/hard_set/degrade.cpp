#include "degrade.hpp"

#include <algorithm>
#include <vector>

namespace uno::hard_set {
namespace {

constexpr int kReferenceWidth = 640;
constexpr int kMotionBlurPx = 15;      // horizontal box length at 640 px: a fast pan in a 1/30 s exposure
constexpr int kLowTextureBlurPx = 21;  // box side at 640 px
constexpr int kLowTextureContrastPercent = 20;
constexpr int kDarkGainPercent = 35;     // an auto-exposure overshoot
constexpr int kBrightGainPercent = 220;  // saturates the highlights
constexpr int kBlurEvery = 4;            // every 4th frame after the clean start is blurred
constexpr int kCleanStartFifths = 1;

int scaled(int px_at_640, int width) { return std::max(3, (px_at_640 * width / kReferenceWidth) | 1); }

// Running box sums along rows (horizontal == true) or columns.
void box_pass(Image& image, int length, bool horizontal) {
  const int w = image.width(), h = image.height();
  const int lines = horizontal ? h : w, size = horizontal ? w : h, r = length / 2;
  std::vector<std::uint8_t> line(static_cast<std::size_t>(size));
  for (int l = 0; l < lines; ++l) {
    auto at = [&](int i) -> std::uint8_t& { return horizontal ? image.at(i, l) : image.at(l, i); };
    for (int i = 0; i < size; ++i) line[static_cast<std::size_t>(i)] = at(i);
    for (int i = 0; i < size; ++i) {
      int sum = 0;
      for (int k = -r; k <= r; ++k) sum += line[static_cast<std::size_t>(std::clamp(i + k, 0, size - 1))];
      at(i) = static_cast<std::uint8_t>((sum + r) / length);
    }
  }
}

void gain(Image& image, int percent) {
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x)
      image.at(x, y) = static_cast<std::uint8_t>(std::min(255, image.at(x, y) * percent / 100));
  }
}

void low_texture(Image& image) {
  const int side = scaled(kLowTextureBlurPx, image.width());
  box_pass(image, side, true);
  box_pass(image, side, false);
  std::int64_t sum = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y);
  }
  const int mean = static_cast<int>(sum / (static_cast<std::int64_t>(image.width()) * image.height()));
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) {
      image.at(x, y) = static_cast<std::uint8_t>(mean + (image.at(x, y) - mean) * kLowTextureContrastPercent / 100);
    }
  }
}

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
  switch (d) {
    case Degradation::kNone: return;
    case Degradation::kMotionBlur: box_pass(image, scaled(kMotionBlurPx, image.width()), true); return;
    case Degradation::kDark: gain(image, kDarkGainPercent); return;
    case Degradation::kBright: gain(image, kBrightGainPercent); return;
    case Degradation::kBlack:
      for (int y = 0; y < image.height(); ++y) std::fill(image.row(y), image.row(y) + image.width(), 0);
      return;
    case Degradation::kLowTexture: low_texture(image); return;
  }
}

}  // namespace uno::hard_set
