// Renderer: casts one ray per sub-pixel sample into a Scene and shades the
// hits from the TextureAtlas. Exact ray-rectangle intersection, written so
// that it is cheap: for a fixed camera, the inverse depth w = 1/z of a
// rectangle's plane along the ray through pixel (u, v) is affine in (u, v),
// and so are s*w and t*w (s, t the hit's coordinates on the rectangle). A
// hit test is then three affine evaluations and four comparisons, with no
// division; the division happens once, for the winning rectangle.
//
// Acceleration: the image is cut into tiles; each tile keeps the rectangles
// whose (near-clipped) projection can reach it, refined by the exact
// half-plane tests at the tile's corners, minus those hidden behind a
// rectangle that covers the whole tile. Tiles left with a single covering
// rectangle skip the hit tests altogether.
//
// Anti-aliasing: 4 rotated-grid samples per pixel at geometric edges;
// inside a rectangle the pixel is shaded once with a trilinear mip lookup
// (the texture is pre-filtered, so the box filter would add nothing).
// All buffers are allocated in create(); render() never allocates.
#pragma once

#include <cstdint>
#include <vector>

#include "synthetic/scene.hpp"
#include "synthetic/texture_atlas.hpp"
#include "uno/image.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno::synthetic {

inline constexpr int kTileSizePx = 8;
inline constexpr int kMaxCandidatesPerTile = 32;  // beyond it, a tile tests every visible rectangle
inline constexpr double kNearClipM = 0.05;        // hits closer than this are ignored
inline constexpr double kInvNearClip = 1.0 / kNearClipM;

struct PinholeIntrinsics {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  int width = 0, height = 0;
};

// f(u, v) = a_u * u + a_v * v + a_0 over pixel coordinates.
struct PixelAffine {
  double a_u = 0, a_v = 0, a_0 = 0;
  double at(double u, double v) const { return a_u * u + a_v * v + a_0; }
};

class Renderer {
 public:
  // scene and atlas must outlive the renderer.
  static Result<Renderer> create(const Scene* scene, const TextureAtlas* atlas, const PinholeIntrinsics& k);

  // image is resized to width x height (no allocation once reserved);
  // depth_m (optional, width * height) receives the z of the pixel-centre
  // ray's hit, 0 where nothing is hit.
  void render(const SE3& T_world_cam, Image* image, float* depth_m);
  // Depth only, one ray per pixel centre: much cheaper than render(), and
  // it never reads the atlas (an empty one will do).
  void render_depth(const SE3& T_world_cam, float* depth_m);

  const PinholeIntrinsics& intrinsics() const { return k_; }

 private:
  // Per-frame state of one rectangle that faces the camera.
  struct Face {
    PixelAffine w, sw, tw;
    double size_s = 0, size_t = 0;
    int quad = 0;
  };

  Renderer(const Scene* scene, const TextureAtlas* atlas, const PinholeIntrinsics& k);
  void prepare(const SE3& T_world_cam);
  void setup_face(int quad_index, const SE3& T_world_cam);
  void bin_face(int face_index, int px0, int py0, int px1, int py1);
  void cull_occluded();
  int trace(double u, double v, const std::uint16_t* candidates, int count) const;
  double shade(int face_index, double u, double v) const;
  double shade_miss(double u, double v) const;
  double shade_sample(int face_index, double u, double v) const {
    return face_index >= 0 ? shade(face_index, u, v) : shade_miss(u, v);
  }
  void candidates_of(int tile, const std::uint16_t** list, int* count) const;
  void render_tile(int tx, int ty, Image* image, float* depth_m) const;

  const Scene* scene_;
  const TextureAtlas* atlas_;
  PinholeIntrinsics k_;
  int tiles_x_ = 0, tiles_y_ = 0;
  Mat3 R_world_cam_ = Mat3::Identity();

  std::vector<Face> faces_;                 // capacity kMaxPrimitives
  std::vector<std::uint16_t> all_faces_;    // 0..n-1, for overflowing tiles
  std::vector<std::uint16_t> tile_count_;   // kMaxCandidatesPerTile + 1 = overflow
  std::vector<std::uint16_t> tile_faces_;   // kMaxCandidatesPerTile per tile
  std::vector<double> tile_occluder_w_;     // largest min-w of a covering face, 0 = none
  int face_count_ = 0;
};

}  // namespace uno::synthetic
