#include "synthetic/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "synthetic/det_math.hpp"

namespace uno::synthetic {
namespace {

// Rotated-grid supersampling: four distinct x and y offsets, so that near
// horizontal and near vertical edges (walls, buildings) get four coverage
// levels instead of two.
constexpr int kSamplesPerPixel = 4;
constexpr std::array<double, kSamplesPerPixel> kSampleDu = {-0.375, 0.125, 0.375, -0.125};
constexpr std::array<double, kSamplesPerPixel> kSampleDv = {-0.125, -0.375, 0.125, 0.375};

// Detail texture: full strength when a pixel covers <= 1/4 texel (lod <= -2),
// faded out by lod -1 where it would start to alias.
constexpr double kDetailFullLod = -2.0;
constexpr double kDetailGain = 0.25;
constexpr int kDetailMask = kDetailTileSize - 1;

// Sky (rays that hit nothing): bright, smooth, brighter towards the zenith.
constexpr double kSkyHorizonGrey = 175.0;
constexpr double kSkyZenithGrey = 235.0;

constexpr std::array<double, kMaxMipLevels> make_inverse_powers_of_two() {
  std::array<double, kMaxMipLevels> p{};
  double v = 1.0;
  for (auto& x : p) {
    x = v;
    v *= 0.5;
  }
  return p;
}
constexpr std::array<double, kMaxMipLevels> kInvPow2 = make_inverse_powers_of_two();

// floor() for the texel lookups without a libm call (baseline x86-64 has no
// rounding instruction): texel coordinates are > -1 (hits lie on the
// rectangle, whose texture starts at 0), so truncating x + 1 is exact.
int floor_above_minus_one(double x) { return static_cast<int>(x + 1.0) - 1; }

double bilinear(const std::uint8_t* texels, const MipLevel& level, double x, double y) {
  const double px = std::max(x - 0.5, -0.5), py = std::max(y - 0.5, -0.5);
  const int ix = floor_above_minus_one(px), iy = floor_above_minus_one(py);
  const double wx = px - ix, wy = py - iy;
  const int last_x = level.width - 1, last_y = level.height - 1;
  const int x0 = std::clamp(ix, 0, last_x), x1 = std::clamp(ix + 1, 0, last_x);
  const int y0 = std::clamp(iy, 0, last_y), y1 = std::clamp(iy + 1, 0, last_y);
  const std::uint8_t* row0 = texels + level.offset + static_cast<std::size_t>(y0) * static_cast<std::size_t>(level.width);
  const std::uint8_t* row1 = texels + level.offset + static_cast<std::size_t>(y1) * static_cast<std::size_t>(level.width);
  const double t00 = row0[x0], t10 = row0[x1], t01 = row1[x0], t11 = row1[x1];
  const double top = t00 + (t10 - t00) * wx;
  const double bottom = t01 + (t11 - t01) * wx;
  return top + (bottom - top) * wy;
}

double detail_sample(const std::uint8_t* tile, double x, double y) {
  const double px = std::max(x - 0.5, -0.5), py = std::max(y - 0.5, -0.5);
  const int ix = floor_above_minus_one(px), iy = floor_above_minus_one(py);
  const double wx = px - ix, wy = py - iy;
  const int x0 = ix & kDetailMask, x1 = (ix + 1) & kDetailMask;
  const int y0 = iy & kDetailMask, y1 = (iy + 1) & kDetailMask;
  const double t00 = tile[y0 * kDetailTileSize + x0], t10 = tile[y0 * kDetailTileSize + x1];
  const double t01 = tile[y1 * kDetailTileSize + x0], t11 = tile[y1 * kDetailTileSize + x1];
  const double top = t00 + (t10 - t00) * wx;
  const double bottom = t01 + (t11 - t01) * wx;
  return top + (bottom - top) * wy - 128.0;
}

std::uint8_t to_grey(double v) { return static_cast<std::uint8_t>(std::clamp(v, 0.0, 255.0) + 0.5); }

}  // namespace

Renderer::Renderer(const Scene* scene, const TextureAtlas* atlas, const PinholeIntrinsics& k)
    : scene_(scene), atlas_(atlas), k_(k) {}

Result<Renderer> Renderer::create(const Scene* scene, const TextureAtlas* atlas, const PinholeIntrinsics& k) {
  if (k.width <= 0 || k.height <= 0 || !(k.fx > 0) || !(k.fy > 0)) {
    return usage_error("synthetic renderer: bad intrinsics");
  }
  Renderer r(scene, atlas, k);
  r.tiles_x_ = (k.width + kTileSizePx - 1) / kTileSizePx;
  r.tiles_y_ = (k.height + kTileSizePx - 1) / kTileSizePx;
  const auto tiles = static_cast<std::size_t>(r.tiles_x_) * static_cast<std::size_t>(r.tiles_y_);
  r.faces_.resize(kMaxPrimitives);
  r.all_faces_.resize(kMaxPrimitives);
  r.tile_count_.resize(tiles);
  r.tile_faces_.resize(tiles * kMaxCandidatesPerTile);
  r.tile_occluder_w_.resize(tiles);
  return r;
}

// The nearest face hit by the ray through (u, v), -1 if none. Ties go to the
// lower face index, in every tile alike.
int Renderer::trace(double u, double v, const std::uint16_t* candidates, int count) const {
  int best = -1;
  double best_w = 0.0;
  for (int i = 0; i < count; ++i) {
    const Face& f = faces_[candidates[i]];
    const double w = f.w.at(u, v);
    if (w <= best_w || w > kInvNearClip) continue;
    const double sw = f.sw.at(u, v);
    if (sw < 0.0 || sw > f.size_s * w) continue;
    const double tw = f.tw.at(u, v);
    if (tw < 0.0 || tw > f.size_t * w) continue;
    best = candidates[i];
    best_w = w;
  }
  return best;
}

double Renderer::shade(int face_index, double u, double v) const {
  const Face& f = faces_[static_cast<std::size_t>(face_index)];
  const QuadTexture& tex = atlas_->texture(f.quad);
  const double inv_w = 1.0 / f.w.at(u, v);
  const double s = f.sw.at(u, v) * inv_w;
  const double t = f.tw.at(u, v) * inv_w;
  // Pixel footprint on the surface from the analytic derivatives of s and t
  // (isotropic mip selection: grazing surfaces blur rather than alias).
  const double ds_du = (f.sw.a_u - s * f.w.a_u) * inv_w, ds_dv = (f.sw.a_v - s * f.w.a_v) * inv_w;
  const double dt_du = (f.tw.a_u - t * f.w.a_u) * inv_w, dt_dv = (f.tw.a_v - t * f.w.a_v) * inv_w;
  const double footprint2 =
      std::max(ds_du * ds_du + dt_du * dt_du, ds_dv * ds_dv + dt_dv * dt_dv) * (tex.inv_texel_m * tex.inv_texel_m);
  const double lod = footprint2 > 1e-30 ? 0.5 * approx_log2(footprint2) : -100.0;

  const double x = s * tex.inv_texel_m, y = t * tex.inv_texel_m;
  const std::uint8_t* texels = atlas_->texels();
  double value;
  if (lod <= 0.0) {
    value = bilinear(texels, tex.levels[0], x, y);
  } else {
    const double level = std::min(lod, static_cast<double>(tex.level_count - 1));
    const int l0 = static_cast<int>(level);
    const double frac = level - l0;
    const double scale0 = kInvPow2[static_cast<std::size_t>(l0)];
    value = bilinear(texels, tex.levels[static_cast<std::size_t>(l0)], x * scale0, y * scale0);
    if (frac > 0.0) {
      const double scale1 = kInvPow2[static_cast<std::size_t>(l0 + 1)];
      const double next = bilinear(texels, tex.levels[static_cast<std::size_t>(l0 + 1)], x * scale1, y * scale1);
      value += (next - value) * frac;
    }
  }
  const double detail_weight = std::clamp(kDetailFullLod + 1.0 - lod, 0.0, 1.0);
  if (detail_weight > 0.0) {
    const double dx = x * kDetailTexelsPerTexel + tex.detail_offset_s;
    const double dy = y * kDetailTexelsPerTexel + tex.detail_offset_t;
    value += kDetailGain * detail_weight * detail_sample(atlas_->detail_tile(), dx, dy);
  }
  return value;
}

double Renderer::shade_miss(double u, double v) const {
  if (!scene_->has_sky) return 0.0;
  const Vec3 d_c((u - k_.cx) / k_.fx, (v - k_.cy) / k_.fy, 1.0);
  const Vec3 d_w = R_world_cam_ * d_c;
  const double up = std::max(0.0, -d_w.y() / d_w.norm());  // world y points down
  return kSkyHorizonGrey + (kSkyZenithGrey - kSkyHorizonGrey) * up;
}

void Renderer::render_tile(int tx, int ty, Image* image, float* depth_m) const {
  const int tile = ty * tiles_x_ + tx;
  const std::uint16_t* list = nullptr;
  int count = 0;
  candidates_of(tile, &list, &count);
  const bool single_cover = count == 1 && tile_occluder_w_[static_cast<std::size_t>(tile)] > 0.0;
  const int x_end = std::min(tx * kTileSizePx + kTileSizePx, k_.width);
  const int y_end = std::min(ty * kTileSizePx + kTileSizePx, k_.height);
  for (int y = ty * kTileSizePx; y < y_end; ++y) {
    std::uint8_t* row = image->row(y);
    float* depth_row = depth_m != nullptr ? depth_m + static_cast<std::size_t>(y) * k_.width : nullptr;
    const double v = y;
    for (int x = tx * kTileSizePx; x < x_end; ++x) {
      const double u = x;
      if (single_cover) {
        row[x] = to_grey(shade(list[0], u, v));
        if (depth_row != nullptr) depth_row[x] = static_cast<float>(1.0 / faces_[list[0]].w.at(u, v));
        continue;
      }
      std::array<int, kSamplesPerPixel> hit{};
      bool uniform = true;
      for (int k = 0; k < kSamplesPerPixel; ++k) {
        hit[static_cast<std::size_t>(k)] = trace(u + kSampleDu[static_cast<std::size_t>(k)],
                                                 v + kSampleDv[static_cast<std::size_t>(k)], list, count);
        uniform = uniform && hit[static_cast<std::size_t>(k)] == hit[0];
      }
      double value;
      if (uniform) {
        value = shade_sample(hit[0], u, v);
      } else {
        double sum = 0.0;
        for (int k = 0; k < kSamplesPerPixel; ++k) {
          sum += shade_sample(hit[static_cast<std::size_t>(k)], u + kSampleDu[static_cast<std::size_t>(k)],
                              v + kSampleDv[static_cast<std::size_t>(k)]);
        }
        value = sum * (1.0 / kSamplesPerPixel);
      }
      row[x] = to_grey(value);
      if (depth_row != nullptr) {
        const int centre = trace(u, v, list, count);
        depth_row[x] = centre >= 0 ? static_cast<float>(1.0 / faces_[static_cast<std::size_t>(centre)].w.at(u, v))
                                   : 0.0f;
      }
    }
  }
}

void Renderer::render(const SE3& T_world_cam, Image* image, float* depth_m) {
  prepare(T_world_cam);
  image->resize(k_.width, k_.height);
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) render_tile(tx, ty, image, depth_m);
  }
}

void Renderer::render_depth(const SE3& T_world_cam, float* depth_m) {
  prepare(T_world_cam);
  for (int ty = 0; ty < tiles_y_; ++ty) {
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::uint16_t* list = nullptr;
      int count = 0;
      candidates_of(ty * tiles_x_ + tx, &list, &count);
      const int x_end = std::min(tx * kTileSizePx + kTileSizePx, k_.width);
      const int y_end = std::min(ty * kTileSizePx + kTileSizePx, k_.height);
      for (int y = ty * kTileSizePx; y < y_end; ++y) {
        for (int x = tx * kTileSizePx; x < x_end; ++x) {
          const int hit = trace(x, y, list, count);
          depth_m[static_cast<std::size_t>(y) * k_.width + x] =
              hit >= 0 ? static_cast<float>(1.0 / faces_[static_cast<std::size_t>(hit)].w.at(x, y)) : 0.0f;
        }
      }
    }
  }
}

}  // namespace uno::synthetic
