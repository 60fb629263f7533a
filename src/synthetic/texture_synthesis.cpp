#include "synthetic/texture_synthesis.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace uno::synthetic {
namespace {

// Background octaves: the coarsest spacing is a multiple of the largest
// shape, each next one kOctaveRatio finer, amplitudes gently decreasing so
// that fine octaves still carry visible texture.
constexpr int kMaxOctaves = 6;
constexpr double kCoarsestSpacingPerShape = 2.0;
constexpr double kOctaveRatio = 3.0;
constexpr std::array<double, kMaxOctaves> kOctaveWeights = {1.0, 0.8, 0.65, 0.55, 0.45, 0.4};
// Noise finer than this many texels would only be smoothed away again.
constexpr double kMinNoiseSpacingTexels = 3.0;
constexpr double kGrainSpacingTexels = 2.5;

// Shape bands: each kShapeBandRatio smaller; shapes narrower than
// kMinShapeTexels would be blurred into noise by the texel grid.
constexpr double kShapeBandRatio = 2.5;
constexpr double kMinShapeTexels = 4.0;
// A shape's area relative to band_size^2 on average (sizes and aspect drawn below).
constexpr double kMeanShapeAreaFactor = 0.6;
constexpr float kMinShapeGrey = 15.0f;
constexpr float kMaxShapeGrey = 240.0f;
constexpr float kMinOpacity = 0.6f;

float smoothstep_weight(float u) { return u * u * (3.0f - 2.0f * u); }

float uniform(Prng* prng, float lo, float hi) { return lo + (hi - lo) * static_cast<float>(prng->uniform01()); }

// Adds amplitude * noise, noise in [-1, 1], lattice spacing in texels.
void add_value_noise(int width, int height, double spacing_texels, float amplitude, Prng* prng,
                     SynthesisScratch* scratch) {
  const double inv_spacing = 1.0 / spacing_texels;
  const int cells_x = static_cast<int>(std::ceil(width * inv_spacing)) + 2;
  const int cells_y = static_cast<int>(std::ceil(height * inv_spacing)) + 2;
  // A random sub-cell phase so that lattice lines of all octaves never align.
  const double phase_x = prng->uniform01();
  const double phase_y = prng->uniform01();
  std::vector<float>& lattice = scratch->lattice;
  lattice.resize(static_cast<std::size_t>(cells_x) * static_cast<std::size_t>(cells_y));
  for (float& v : lattice) v = uniform(prng, -1.0f, 1.0f);

  scratch->column_cell.resize(static_cast<std::size_t>(width));
  scratch->column_weight.resize(static_cast<std::size_t>(width));
  for (int i = 0; i < width; ++i) {
    const double p = (i + 0.5) * inv_spacing + phase_x;
    const double cell = std::floor(p);
    scratch->column_cell[static_cast<std::size_t>(i)] = static_cast<int>(cell);
    scratch->column_weight[static_cast<std::size_t>(i)] = smoothstep_weight(static_cast<float>(p - cell));
  }
  for (int j = 0; j < height; ++j) {
    const double p = (j + 0.5) * inv_spacing + phase_y;
    const double cell = std::floor(p);
    const float wy = smoothstep_weight(static_cast<float>(p - cell));
    const float* row0 = lattice.data() + static_cast<std::size_t>(cell) * static_cast<std::size_t>(cells_x);
    const float* row1 = row0 + cells_x;
    float* out = scratch->field.data() + static_cast<std::size_t>(j) * static_cast<std::size_t>(width);
    for (int i = 0; i < width; ++i) {
      const int c = scratch->column_cell[static_cast<std::size_t>(i)];
      const float wx = scratch->column_weight[static_cast<std::size_t>(i)];
      const float top = row0[c] + (row0[c + 1] - row0[c]) * wx;
      const float bottom = row1[c] + (row1[c + 1] - row1[c]) * wx;
      out[i] += amplitude * (top + (bottom - top) * wy);
    }
  }
}

struct Shape {
  enum Kind { kRect, kDisc, kBar } kind = kRect;
  float cx = 0, cy = 0;        // centre, texels
  float hx = 0, hy = 0;        // half extents (radius in hx for discs), texels
  float cos_a = 1, sin_a = 0;  // bar orientation
  float grey = 128, opacity = 1;
};

Shape random_shape(Prng* prng, double band_texels, int width, int height) {
  Shape shape;
  const std::uint32_t pick = prng->uniform(10);
  shape.kind = pick < 5 ? Shape::kRect : (pick < 8 ? Shape::kDisc : Shape::kBar);
  const float size = static_cast<float>(band_texels) * uniform(prng, 0.5f, 1.0f);
  const float aspect = uniform(prng, 1.0f, shape.kind == Shape::kBar ? 6.0f : 2.5f);
  shape.hx = 0.5f * size;
  shape.hy = shape.kind == Shape::kDisc ? shape.hx : 0.5f * size / aspect;
  if (shape.kind == Shape::kRect && prng->uniform(2) == 0) std::swap(shape.hx, shape.hy);
  shape.cx = uniform(prng, -shape.hx, static_cast<float>(width) + shape.hx);
  shape.cy = uniform(prng, -shape.hx, static_cast<float>(height) + shape.hx);
  if (shape.kind == Shape::kBar) {
    // A uniformly random direction without trigonometry: reject points
    // outside the unit disc, normalise the rest.
    float x, y, r2;
    do {
      x = uniform(prng, -1.0f, 1.0f);
      y = uniform(prng, -1.0f, 1.0f);
      r2 = x * x + y * y;
    } while (r2 > 1.0f || r2 < 1e-4f);
    const float inv_r = 1.0f / std::sqrt(r2);
    shape.cos_a = x * inv_r;
    shape.sin_a = y * inv_r;
  }
  shape.grey = uniform(prng, kMinShapeGrey, kMaxShapeGrey);
  shape.opacity = uniform(prng, kMinOpacity, 1.0f);
  return shape;
}

// Fraction of texel [i, i+1] covered by the interval [lo, hi].
float interval_overlap(int i, float lo, float hi) {
  return std::clamp(std::min(static_cast<float>(i + 1), hi) - std::max(static_cast<float>(i), lo), 0.0f, 1.0f);
}

float shape_coverage(const Shape& shape, int i, int j) {
  switch (shape.kind) {
    case Shape::kRect:
      return interval_overlap(i, shape.cx - shape.hx, shape.cx + shape.hx) *
             interval_overlap(j, shape.cy - shape.hy, shape.cy + shape.hy);
    case Shape::kDisc: {
      const float dx = i + 0.5f - shape.cx, dy = j + 0.5f - shape.cy;
      return std::clamp(shape.hx - std::sqrt(dx * dx + dy * dy) + 0.5f, 0.0f, 1.0f);
    }
    case Shape::kBar: {
      const float dx = i + 0.5f - shape.cx, dy = j + 0.5f - shape.cy;
      const float lx = dx * shape.cos_a + dy * shape.sin_a;
      const float ly = -dx * shape.sin_a + dy * shape.cos_a;
      const float sd = std::max(std::abs(lx) - shape.hx, std::abs(ly) - shape.hy);
      return std::clamp(0.5f - sd, 0.0f, 1.0f);
    }
  }
  return 0.0f;
}

void paint_shape(const Shape& shape, int width, int height, float* field) {
  // The bounding radius covers a rotated bar too.
  const float reach = std::max(shape.hx, shape.hy) + 1.0f;
  const int i0 = std::max(0, static_cast<int>(std::floor(shape.cx - reach)));
  const int i1 = std::min(width - 1, static_cast<int>(std::ceil(shape.cx + reach)));
  const int j0 = std::max(0, static_cast<int>(std::floor(shape.cy - reach)));
  const int j1 = std::min(height - 1, static_cast<int>(std::ceil(shape.cy + reach)));
  for (int j = j0; j <= j1; ++j) {
    float* row = field + static_cast<std::size_t>(j) * static_cast<std::size_t>(width);
    for (int i = i0; i <= i1; ++i) {
      const float alpha = shape_coverage(shape, i, j) * shape.opacity;
      if (alpha > 0.0f) row[i] += (shape.grey - row[i]) * alpha;
    }
  }
}

void paint_shapes(const TextureStyle& style, int width, int height, Prng* prng, float* field) {
  const double texels_per_m = 1.0 / style.texel_m;
  const double area_texels = static_cast<double>(width) * static_cast<double>(height);
  const double smallest_texels = std::max(style.smallest_shape_m * texels_per_m, kMinShapeTexels);
  for (double band = style.largest_shape_m * texels_per_m; band >= smallest_texels; band /= kShapeBandRatio) {
    const double count = style.shape_coverage * area_texels / (band * band * kMeanShapeAreaFactor);
    const auto n = static_cast<std::int64_t>(count + 0.5);
    for (std::int64_t k = 0; k < n; ++k) paint_shape(random_shape(prng, band, width, height), width, height, field);
  }
}

}  // namespace

void synthesize_texture(const TextureStyle& style, int width, int height, std::uint64_t seed,
                        SynthesisScratch* scratch, std::uint8_t* out) {
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  scratch->field.assign(n, static_cast<float>(style.base_grey));
  Prng prng(seed);

  const double texels_per_m = 1.0 / style.texel_m;
  double spacing = kCoarsestSpacingPerShape * style.largest_shape_m * texels_per_m;
  double weight_sum = 0.0;
  int octaves = 0;
  for (double s = spacing; octaves < kMaxOctaves && s >= kMinNoiseSpacingTexels; s /= kOctaveRatio) {
    weight_sum += kOctaveWeights[static_cast<std::size_t>(octaves++)];
  }
  for (int k = 0; k < octaves; ++k, spacing /= kOctaveRatio) {
    const double amplitude = style.noise_amplitude * kOctaveWeights[static_cast<std::size_t>(k)] / weight_sum;
    add_value_noise(width, height, spacing, static_cast<float>(amplitude), &prng, scratch);
  }
  paint_shapes(style, width, height, &prng, scratch->field.data());
  add_value_noise(width, height, kGrainSpacingTexels, static_cast<float>(style.grain_amplitude), &prng, scratch);

  const float shade = static_cast<float>(style.shade);
  for (std::size_t k = 0; k < n; ++k) {
    const float v = std::clamp(scratch->field[k] * shade, 0.0f, 255.0f);
    out[k] = static_cast<std::uint8_t>(v + 0.5f);
  }
}

void add_periodic_value_noise(int size, int spacing_texels, float amplitude, Prng* prng, float* field) {
  const int cells = size / spacing_texels;
  std::vector<float> lattice(static_cast<std::size_t>(cells) * static_cast<std::size_t>(cells));
  for (float& v : lattice) v = uniform(prng, -1.0f, 1.0f);
  const float inv_spacing = 1.0f / static_cast<float>(spacing_texels);
  for (int j = 0; j < size; ++j) {
    const int cy = j / spacing_texels;
    const float wy = smoothstep_weight(static_cast<float>(j % spacing_texels) * inv_spacing);
    const float* row0 = lattice.data() + static_cast<std::size_t>(cy) * static_cast<std::size_t>(cells);
    const float* row1 = lattice.data() + static_cast<std::size_t>((cy + 1) % cells) * static_cast<std::size_t>(cells);
    for (int i = 0; i < size; ++i) {
      const int cx0 = i / spacing_texels;
      const int cx1 = (cx0 + 1) % cells;
      const float wx = smoothstep_weight(static_cast<float>(i % spacing_texels) * inv_spacing);
      const float top = row0[cx0] + (row0[cx1] - row0[cx0]) * wx;
      const float bottom = row1[cx0] + (row1[cx1] - row1[cx0]) * wx;
      field[static_cast<std::size_t>(j) * static_cast<std::size_t>(size) + static_cast<std::size_t>(i)] +=
          amplitude * (top + (bottom - top) * wy);
    }
  }
}

}  // namespace uno::synthetic
