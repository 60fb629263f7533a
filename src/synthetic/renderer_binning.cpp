// The Renderer's per-frame set-up: each rectangle that faces the camera
// becomes a Face (its hit conditions as affine functions of the pixel), is
// binned into the tiles its projection can reach, and the faces hidden
// behind a tile's covering face are culled (renderer.hpp says why).
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "synthetic/renderer.hpp"

namespace uno::synthetic {
namespace {

// Tile tests are exact up to rounding; keep a relative margin so that a
// sample which the per-sample test would accept is never culled.
constexpr double kTileTestMargin = 1e-9;
constexpr double kMinPlaneDistanceM = 1e-9;

struct Range {
  double lo, hi;
};

// Range of an affine function over the rectangle [u0, u1] x [v0, v1].
Range affine_range(const PixelAffine& f, double u0, double u1, double v0, double v1) {
  const double fu0 = f.a_u * u0, fu1 = f.a_u * u1;
  const double fv0 = f.a_v * v0, fv1 = f.a_v * v1;
  const double lo = (std::min(fu0, fu1) + std::min(fv0, fv1)) + f.a_0;
  const double hi = (std::max(fu0, fu1) + std::max(fv0, fv1)) + f.a_0;
  const double slack = kTileTestMargin *
                       ((std::max(std::abs(fu0), std::abs(fu1)) + std::max(std::abs(fv0), std::abs(fv1))) +
                        std::abs(f.a_0));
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

}  // namespace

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
  std::array<Vec3, 4> corners = {p0_c, p0_c + quad.size_s_m * es_c, p0_c + quad.size_s_m * es_c + quad.size_t_m * et_c,
                                 p0_c + quad.size_t_m * et_c};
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

}  // namespace uno::synthetic
