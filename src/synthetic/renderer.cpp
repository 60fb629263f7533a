#include "synthetic/renderer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "synthetic/det_math.hpp"

namespace uno::synthetic {
namespace {

// Rotated-grid supersampling: four distinct x and y offsets, so that near
// horizontal and near vertical edges (walls, buildings) get four coverage
// levels instead of two.
constexpr int kSamplesPerPixel = 4;
constexpr std::array<double, kSamplesPerPixel> kSampleDu = {-0.375, 0.125, 0.375, -0.125};
constexpr std::array<double, kSamplesPerPixel> kSampleDv = {-0.125, -0.375, 0.125, 0.375};

// Tile tests are exact up to rounding; keep a relative margin so that a
// sample which the per-sample test would accept is never culled.
constexpr double kTileTestMargin = 1e-9;
constexpr double kMinPlaneDistanceM = 1e-9;
constexpr double kInvNearClip = 1.0 / kNearClipM;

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

struct Range {
  double lo, hi;
};

// Range of an affine function over the rectangle [u0, u1] x [v0, v1].
Range affine_range(const PixelAffine& f, double u0, double u1, double v0, double v1) {
  const double fu0 = f.a_u * u0, fu1 = f.a_u * u1;
  const double fv0 = f.a_v * v0, fv1 = f.a_v * v1;
  const double lo = (std::min(fu0, fu1) + std::min(fv0, fv1)) + f.a_0;
  const double hi = (std::max(fu0, fu1) + std::max(fv0, fv1)) + f.a_0;
  const double slack = kTileTestMargin * ((std::max(std::abs(fu0), std::abs(fu1)) +
                                           std::max(std::abs(fv0), std::abs(fv1))) + std::abs(f.a_0));
  return {lo - slack, hi + slack};
}

PixelAffine difference(const PixelAffine& a, double scale_a, const PixelAffine& b) {
  return {a.a_u * scale_a - b.a_u, a.a_v * scale_a - b.a_v, a.a_0 * scale_a - b.a_0};
}

// A camera-frame linear form A . (x_n, y_n, 1) in pixel coordinates.
PixelAffine to_pixel_affine(const Vec3& A, const PinholeIntrinsics& k) {
  const double a_u = A.x() / k.fx;
  const double a_v = A.y() / k.fy;
  return {a_u, a_v, A.z() - a_u * k.cx - a_v * k.cy};
}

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

void Renderer::setup_face(int quad_index, const SE3& T_world_cam) {
  const Quad& quad = scene_->quads()[static_cast<std::size_t>(quad_index)];
  const Vec3& c_w = T_world_cam.translation();
  const Vec3 n_w = quad.normal_w();
  const double h = n_w.dot(c_w - quad.origin_w);  // camera's height above the plane
  if (h <= kMinPlaneDistanceM) return;            // seen from behind: invisible

  const Mat3 R_cam_world = T_world_cam.rotation().transpose();
  const Vec3 p0_c = R_cam_world * (quad.origin_w - c_w);
  const Vec3 es_c = R_cam_world * quad.axis_s_w;
  const Vec3 et_c = R_cam_world * quad.axis_t_w;
  const Vec3 n_c = R_cam_world * n_w;

  // Bounding box of the projection after clipping at the near plane.
  std::array<Vec3, 4> corners = {p0_c, p0_c + quad.size_s_m * es_c,
                                 p0_c + quad.size_s_m * es_c + quad.size_t_m * et_c, p0_c + quad.size_t_m * et_c};
  double u_lo = std::numeric_limits<double>::infinity(), u_hi = -u_lo, v_lo = u_lo, v_hi = -u_lo;
  auto extend = [&](const Vec3& p) {
    const double u = k_.fx * (p.x() / p.z()) + k_.cx;
    const double v = k_.fy * (p.y() / p.z()) + k_.cy;
    u_lo = std::min(u_lo, u), u_hi = std::max(u_hi, u);
    v_lo = std::min(v_lo, v), v_hi = std::max(v_hi, v);
  };
  int kept = 0;
  for (int i = 0; i < 4; ++i) {
    const Vec3& a = corners[static_cast<std::size_t>(i)];
    const Vec3& b = corners[static_cast<std::size_t>((i + 1) % 4)];
    const bool a_in = a.z() >= kNearClipM, b_in = b.z() >= kNearClipM;
    if (a_in) extend(a), ++kept;
    if (a_in != b_in) {
      const double f = (kNearClipM - a.z()) / (b.z() - a.z());
      extend(a + f * (b - a)), ++kept;
    }
  }
  if (kept == 0) return;
  // Pixels whose sample footprint [x - 0.5, x + 0.5] meets the box, with a
  // pixel of safety for the rounding of the projection.
  const double max_u = k_.width, max_v = k_.height;
  const int px0 = static_cast<int>(std::clamp(std::floor(u_lo - 0.5) - 1.0, 0.0, max_u));
  const int px1 = static_cast<int>(std::clamp(std::ceil(u_hi + 0.5) + 1.0, -1.0, max_u - 1.0));
  const int py0 = static_cast<int>(std::clamp(std::floor(v_lo - 0.5) - 1.0, 0.0, max_v));
  const int py1 = static_cast<int>(std::clamp(std::ceil(v_hi + 0.5) + 1.0, -1.0, max_v - 1.0));
  if (px0 > px1 || py0 > py1) return;

  Face& face = faces_[static_cast<std::size_t>(face_count_)];
  const Vec3 A_w = -n_c / h;
  face.w = to_pixel_affine(A_w, k_);
  face.sw = to_pixel_affine(es_c - es_c.dot(p0_c) * A_w, k_);
  face.tw = to_pixel_affine(et_c - et_c.dot(p0_c) * A_w, k_);
  face.size_s = quad.size_s_m;
  face.size_t = quad.size_t_m;
  face.quad = quad_index;
  bin_face(face_count_, px0, py0, px1, py1);
  all_faces_[static_cast<std::size_t>(face_count_)] = static_cast<std::uint16_t>(face_count_);
  ++face_count_;
}

void Renderer::bin_face(int face_index, int px0, int py0, int px1, int py1) {
  const Face& f = faces_[static_cast<std::size_t>(face_index)];
  // The conditions of a hit, each affine and >= 0 inside: w > 0 is in the
  // first, the near plane in the last.
  const std::array<PixelAffine, 6> g = {f.w,
                                        f.sw,
                                        difference(f.w, f.size_s, f.sw),
                                        f.tw,
                                        difference(f.w, f.size_t, f.tw),
                                        PixelAffine{-f.w.a_u, -f.w.a_v, kInvNearClip - f.w.a_0}};
  for (int ty = py0 / kTileSizePx; ty <= py1 / kTileSizePx; ++ty) {
    const double v0 = ty * kTileSizePx - 0.5;
    const double v1 = std::min(ty * kTileSizePx + kTileSizePx, k_.height) - 0.5;
    for (int tx = px0 / kTileSizePx; tx <= px1 / kTileSizePx; ++tx) {
      const double u0 = tx * kTileSizePx - 0.5;
      const double u1 = std::min(tx * kTileSizePx + kTileSizePx, k_.width) - 0.5;
      bool reachable = true, covers = true;
      for (const PixelAffine& gi : g) {
        const Range r = affine_range(gi, u0, u1, v0, v1);
        if (r.hi < 0.0) {
          reachable = false;
          break;
        }
        covers = covers && r.lo > 0.0;
      }
      if (!reachable) continue;
      const std::size_t tile = static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_) +
                               static_cast<std::size_t>(tx);
      std::uint16_t& count = tile_count_[tile];
      if (count < kMaxCandidatesPerTile) {
        tile_faces_[tile * kMaxCandidatesPerTile + count] = static_cast<std::uint16_t>(face_index);
      }
      if (count <= kMaxCandidatesPerTile) ++count;
      if (covers) {
        tile_occluder_w_[tile] = std::max(tile_occluder_w_[tile], affine_range(f.w, u0, u1, v0, v1).lo);
      }
    }
  }
}

void Renderer::cull_occluded() {
  for (int ty = 0; ty < tiles_y_; ++ty) {
    const double v0 = ty * kTileSizePx - 0.5;
    const double v1 = std::min(ty * kTileSizePx + kTileSizePx, k_.height) - 0.5;
    for (int tx = 0; tx < tiles_x_; ++tx) {
      const std::size_t tile = static_cast<std::size_t>(ty) * static_cast<std::size_t>(tiles_x_) +
                               static_cast<std::size_t>(tx);
      const int count = tile_count_[tile];
      const double occluder_w = tile_occluder_w_[tile];
      if (count < 2 || count > kMaxCandidatesPerTile || occluder_w <= 0.0) continue;
      const double u0 = tx * kTileSizePx - 0.5;
      const double u1 = std::min(tx * kTileSizePx + kTileSizePx, k_.width) - 0.5;
      std::uint16_t* list = &tile_faces_[tile * kMaxCandidatesPerTile];
      int kept = 0;
      for (int i = 0; i < count; ++i) {
        // Never nearer than the covering face anywhere in the tile: hidden.
        if (affine_range(faces_[list[i]].w, u0, u1, v0, v1).hi >= occluder_w) list[kept++] = list[i];
      }
      tile_count_[tile] = static_cast<std::uint16_t>(kept);
    }
  }
}

void Renderer::prepare(const SE3& T_world_cam) {
  R_world_cam_ = T_world_cam.rotation();
  face_count_ = 0;
  std::fill(tile_count_.begin(), tile_count_.end(), std::uint16_t{0});
  std::fill(tile_occluder_w_.begin(), tile_occluder_w_.end(), 0.0);
  for (int q = 0; q < scene_->size(); ++q) setup_face(q, T_world_cam);
  cull_occluded();
}

void Renderer::candidates_of(int tile, const std::uint16_t** list, int* count) const {
  const int n = tile_count_[static_cast<std::size_t>(tile)];
  if (n > kMaxCandidatesPerTile) {
    *list = all_faces_.data();
    *count = face_count_;
  } else {
    *list = &tile_faces_[static_cast<std::size_t>(tile) * kMaxCandidatesPerTile];
    *count = n;
  }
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
