#include "synthetic/texture_atlas.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/prng.hpp"
#include "synthetic/texture_synthesis.hpp"

namespace uno::synthetic {
namespace {

// Detail tile: value noise on a lattice of kDetailSpacing detail texels,
// i.e. one base texel, so it adds exactly the structure the base map is too
// coarse to hold. Two octaves keep it from looking like a grid of blobs.
constexpr int kDetailSpacing = 4;
constexpr float kDetailAmplitude = 100.0f;
constexpr float kDetailSecondOctave = 0.5f;
constexpr std::uint64_t kDetailOffsetSalt = 0x64657461696cULL;  // "detail"

// 2x2 box filter with edge clamping for odd sizes, rounded to nearest.
void downsample(const std::uint8_t* src, int w, int h, std::uint8_t* dst, int dw, int dh) {
  for (int j = 0; j < dh; ++j) {
    const int j0 = std::min(2 * j, h - 1), j1 = std::min(2 * j + 1, h - 1);
    const std::uint8_t* r0 = src + static_cast<std::size_t>(j0) * static_cast<std::size_t>(w);
    const std::uint8_t* r1 = src + static_cast<std::size_t>(j1) * static_cast<std::size_t>(w);
    for (int i = 0; i < dw; ++i) {
      const int i0 = std::min(2 * i, w - 1), i1 = std::min(2 * i + 1, w - 1);
      const int sum = r0[i0] + r0[i1] + r1[i0] + r1[i1];
      dst[static_cast<std::size_t>(j) * static_cast<std::size_t>(dw) + static_cast<std::size_t>(i)] =
          static_cast<std::uint8_t>((sum + 2) >> 2);
    }
  }
}

// Level-0 size of a rectangle's texture, or an error naming the limit.
Result<MipLevel> base_level(const Quad& quad, int index) {
  const double w = std::ceil(quad.size_s_m / quad.style.texel_m);
  const double h = std::ceil(quad.size_t_m / quad.style.texel_m);
  if (w * h > static_cast<double>(kMaxQuadTexels)) {
    return usage_error("synthetic scene: rectangle " + std::to_string(index) + " needs " +
                       std::to_string(static_cast<long long>(w * h)) + " texels (kMaxQuadTexels = " +
                       std::to_string(kMaxQuadTexels) + ")");
  }
  MipLevel level;
  level.width = std::max(1, static_cast<int>(w));
  level.height = std::max(1, static_cast<int>(h));
  return level;
}

std::vector<std::uint8_t> make_detail_tile(std::uint64_t seed) {
  constexpr int n = kDetailTileSize;
  std::vector<float> field(static_cast<std::size_t>(n) * n, 0.0f);
  Prng prng(seed);
  add_periodic_value_noise(n, kDetailSpacing, kDetailAmplitude, &prng, field.data());
  add_periodic_value_noise(n, 2 * kDetailSpacing, kDetailAmplitude * kDetailSecondOctave, &prng, field.data());
  std::vector<std::uint8_t> tile(field.size());
  for (std::size_t k = 0; k < field.size(); ++k) {
    tile[k] = static_cast<std::uint8_t>(std::clamp(128.0f + field[k], 0.0f, 255.0f) + 0.5f);
  }
  return tile;
}

}  // namespace

Result<TextureAtlas> TextureAtlas::build(const Scene& scene, std::uint64_t detail_seed) {
  TextureAtlas atlas;
  const std::span<const Quad> quads = scene.quads();
  atlas.textures_.resize(quads.size());

  // Lay out every pyramid first so that the buffer is allocated exactly once.
  std::size_t total = 0;
  std::size_t largest = 0;
  for (std::size_t q = 0; q < quads.size(); ++q) {
    auto base = base_level(quads[q], static_cast<int>(q));
    if (!base.ok()) return base.error();
    QuadTexture& tex = atlas.textures_[q];
    tex.inv_texel_m = 1.0 / quads[q].style.texel_m;
    MipLevel level = *base;
    largest = std::max(largest, static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height));
    for (tex.level_count = 0; tex.level_count < kMaxMipLevels; ++tex.level_count) {
      level.offset = total;
      tex.levels[static_cast<std::size_t>(tex.level_count)] = level;
      total += static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height);
      if (level.width == 1 && level.height == 1) {
        ++tex.level_count;
        break;
      }
      level.width = (level.width + 1) / 2;
      level.height = (level.height + 1) / 2;
    }
  }
  if (total > kMaxAtlasTexels) {
    return usage_error("synthetic scene: textures need " + std::to_string(total) + " texels (kMaxAtlasTexels = " +
                       std::to_string(kMaxAtlasTexels) + "); use fewer frames");
  }
  atlas.texels_.resize(total);

  SynthesisScratch scratch;
  scratch.field.reserve(largest);
  Prng offsets(Prng::mix(detail_seed, kDetailOffsetSalt));
  for (std::size_t q = 0; q < quads.size(); ++q) {
    QuadTexture& tex = atlas.textures_[q];
    const MipLevel& l0 = tex.levels[0];
    synthesize_texture(quads[q].style, l0.width, l0.height, quads[q].texture_seed, &scratch,
                       atlas.texels_.data() + l0.offset);
    for (int k = 1; k < tex.level_count; ++k) {
      const MipLevel& src = tex.levels[static_cast<std::size_t>(k - 1)];
      const MipLevel& dst = tex.levels[static_cast<std::size_t>(k)];
      downsample(atlas.texels_.data() + src.offset, src.width, src.height, atlas.texels_.data() + dst.offset,
                 dst.width, dst.height);
    }
    tex.detail_offset_s = static_cast<double>(offsets.uniform(kDetailTileSize));
    tex.detail_offset_t = static_cast<double>(offsets.uniform(kDetailTileSize));
  }
  atlas.detail_ = make_detail_tile(detail_seed);
  return atlas;
}

}  // namespace uno::synthetic
