// TextureAtlas: the procedural textures of every rectangle of a scene,
// synthesised once (at sequence creation) into one buffer of mip pyramids,
// plus a small periodic detail tile that adds texture finer than a texel
// when the camera comes close to a surface.
//
// Sampling is trilinear with the level picked from the pixel footprint, so
// distant and grazing surfaces are blurred instead of aliased; aliasing
// would make texture flicker from frame to frame and look like spurious
// motion to a tracker.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "synthetic/scene.hpp"
#include "uno/result.hpp"

namespace uno::synthetic {

// Total texels (all mip levels) a scene may use; about 1.3x the level-0 area.
inline constexpr std::size_t kMaxAtlasTexels = std::size_t{40} << 20;
// Level 0 of one rectangle: bounds the synthesis scratch buffer.
inline constexpr std::size_t kMaxQuadTexels = std::size_t{4} << 20;
inline constexpr int kMaxMipLevels = 14;
// Periodic detail tile: power of two so wrapping is a mask.
inline constexpr int kDetailTileSize = 256;
// Detail texels per base texel along each axis.
inline constexpr double kDetailTexelsPerTexel = 4.0;

struct MipLevel {
  std::size_t offset = 0;  // into the atlas buffer
  int width = 0;
  int height = 0;
};

struct QuadTexture {
  std::array<MipLevel, kMaxMipLevels> levels{};
  int level_count = 0;
  double inv_texel_m = 0.0;  // level 0
  double detail_offset_s = 0.0;  // where this rectangle starts in the detail tile (detail texels)
  double detail_offset_t = 0.0;
};

class TextureAtlas {
 public:
  // Synthesises every rectangle's texture; the content depends only on the
  // rectangle's style, size and texture_seed, and on detail_seed.
  static Result<TextureAtlas> build(const Scene& scene, std::uint64_t detail_seed);

  const QuadTexture& texture(int quad_index) const { return textures_[static_cast<std::size_t>(quad_index)]; }
  const std::uint8_t* texels() const { return texels_.data(); }
  const std::uint8_t* detail_tile() const { return detail_.data(); }
  std::size_t texel_count() const { return texels_.size(); }

 private:
  std::vector<QuadTexture> textures_;
  std::vector<std::uint8_t> texels_;
  std::vector<std::uint8_t> detail_;
};

}  // namespace uno::synthetic
