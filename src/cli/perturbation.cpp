#include "cli/perturbation.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/prng.hpp"

namespace uno::perturb {
namespace {

constexpr int kReferenceWidth = 640;
constexpr int kGaussianQBits = 12;
constexpr int kGaussianMaxRadiusPx = 24;
// A normal draw from twelve uniform 16-bit values (Irwin-Hall): integer
// arithmetic only, so the noise is the same on every platform.
constexpr int kNoiseUniforms = 12;
constexpr std::int64_t kNoiseHalfRange = kNoiseUniforms * 32768;

template <typename Fn>
void for_each_pixel(Image& image, Fn&& fn) {
  for (int y = 0; y < image.height(); ++y) {
    std::uint8_t* row = image.row(y);
    for (int x = 0; x < image.width(); ++x) row[x] = fn(row[x]);
  }
}

std::uint8_t& pixel(Image& image, int line, int i, bool horizontal) {
  return horizontal ? image.at(i, line) : image.at(line, i);
}

// One pass of a symmetric integer kernel (weights[0] at the centre) along rows or columns.
void kernel_pass(Image& image, const std::vector<int>& weights, int weight_sum, bool horizontal) {
  const int lines = horizontal ? image.height() : image.width();
  const int size = horizontal ? image.width() : image.height();
  const int r = static_cast<int>(weights.size()) - 1;
  std::vector<std::uint8_t> line(static_cast<std::size_t>(size));
  for (int l = 0; l < lines; ++l) {
    for (int i = 0; i < size; ++i) line[static_cast<std::size_t>(i)] = pixel(image, l, i, horizontal);
    auto at = [&](int i) { return static_cast<int>(line[static_cast<std::size_t>(std::clamp(i, 0, size - 1))]); };
    for (int i = 0; i < size; ++i) {
      std::int64_t sum = 0;
      for (int k = -r; k <= r; ++k)
        sum += static_cast<std::int64_t>(weights[static_cast<std::size_t>(std::abs(k))]) * at(i + k);
      pixel(image, l, i, horizontal) = static_cast<std::uint8_t>((sum + weight_sum / 2) / weight_sum);
    }
  }
}

}  // namespace

int scaled_to_width(int px_at_640, int width) { return std::max(3, (px_at_640 * width / kReferenceWidth) | 1); }

void box_blur(Image& image, int length, bool horizontal) {
  const int r = length / 2;
  kernel_pass(image, std::vector<int>(static_cast<std::size_t>(r) + 1, 1), 2 * r + 1, horizontal);
}

void gaussian_blur(Image& image, double sigma_px) {
  if (!(sigma_px > 0.0)) return;
  const int r = std::clamp(static_cast<int>(std::ceil(3.0 * sigma_px)), 1, kGaussianMaxRadiusPx);
  std::vector<int> weights(static_cast<std::size_t>(r) + 1);
  int sum = 0;
  for (int k = 0; k <= r; ++k) {
    const double w = std::exp(-0.5 * k * k / (sigma_px * sigma_px));
    weights[static_cast<std::size_t>(k)] = static_cast<int>(std::lround(w * (1 << kGaussianQBits)));
    sum += weights[static_cast<std::size_t>(k)] * (k == 0 ? 1 : 2);
  }
  kernel_pass(image, weights, sum, true);
  kernel_pass(image, weights, sum, false);
}

void apply_gain(Image& image, int gain_permille) {
  for_each_pixel(image, [&](std::uint8_t v) {
    return static_cast<std::uint8_t>(std::clamp(v * gain_permille / 1000, 0, 255));
  });
}

void add_noise(Image& image, double sigma_grey, std::uint64_t seed) {
  Prng prng(seed);
  const auto sigma_q8 = static_cast<std::int64_t>(std::lround(sigma_grey * 256.0));
  // Irwin-Hall: twelve uniforms in [0, 65536) have variance 65536^2, so
  // (sum - mean) / 65536 is a unit normal.
  for_each_pixel(image, [&](std::uint8_t v) {
    std::int64_t sum = 0;
    for (int k = 0; k < kNoiseUniforms; ++k) sum += prng.uniform(65536);
    const std::int64_t delta_q8 = (sum - kNoiseHalfRange) * sigma_q8 / 65536;
    const std::int64_t value = v + (delta_q8 >= 0 ? (delta_q8 + 128) / 256 : -((-delta_q8 + 128) / 256));
    return static_cast<std::uint8_t>(std::clamp<std::int64_t>(value, 0, 255));
  });
}

void fill_black(Image& image) {
  for (int y = 0; y < image.height(); ++y) std::fill(image.row(y), image.row(y) + image.width(), 0);
}

void fill_static(Image& image, std::uint64_t seed) {
  Prng prng(seed);
  for_each_pixel(image, [&](std::uint8_t) { return static_cast<std::uint8_t>(prng.uniform(256)); });
}

void flatten(Image& image, int blur_px, int contrast_percent) {
  box_blur(image, blur_px, true);
  box_blur(image, blur_px, false);
  std::int64_t sum = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width(); ++x) sum += image.at(x, y);
  }
  const int mean = static_cast<int>(sum / (static_cast<std::int64_t>(image.width()) * image.height()));
  for_each_pixel(image,
                 [&](std::uint8_t v) { return static_cast<std::uint8_t>(mean + (v - mean) * contrast_percent / 100); });
}

}  // namespace uno::perturb
