// Scene: the synthetic world as a fixed-capacity list of textured
// rectangles. Planes (ground, walls) are single rectangles; boxes
// (buildings, furniture, parked cars) are up to six of them. Every rectangle
// is one-sided: it is seen only from the side its normal points to, which
// lets room walls face inwards and box faces outwards without special cases.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "synthetic/texture_style.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno::synthetic {

// Enough for a ~600 m street canyon (buildings, parked cars, poles).
inline constexpr int kMaxPrimitives = 1024;

// A rectangle {origin + s * axis_s + t * axis_t : 0 <= s <= size_s, 0 <= t <= size_t}
// in the world frame, visible from the side of normal = axis_s x axis_t.
struct Quad {
  Vec3 origin_w = Vec3::Zero();
  Vec3 axis_s_w = Vec3::UnitX();  // unit
  Vec3 axis_t_w = Vec3::UnitY();  // unit, orthogonal to axis_s_w
  double size_s_m = 1.0;
  double size_t_m = 1.0;
  TextureStyle style;
  std::uint64_t texture_seed = 0;

  Vec3 normal_w() const { return axis_s_w.cross(axis_t_w); }
  Vec3 point_w(double s_m, double t_m) const { return origin_w + s_m * axis_s_w + t_m * axis_t_w; }
};

// Faces of a box, named by their outward normal in the box frame.
enum BoxFace : std::uint8_t {
  kFacePosX = 1 << 0,
  kFaceNegX = 1 << 1,
  kFacePosY = 1 << 2,  // +y is down (world y points down): the bottom face
  kFaceNegY = 1 << 3,  // the top face
  kFacePosZ = 1 << 4,
  kFaceNegZ = 1 << 5,
  kAllFaces = 0x3f,
};

// An oriented box: centre and half extents in its own frame, rotated by
// R_world_box. Only faces in `faces` are added, so faces that can never be
// seen (a building's back, a car's underside) cost no texture memory.
struct Box {
  Vec3 center_w = Vec3::Zero();
  Vec3 half_extent_m = Vec3::Constant(0.5);
  Mat3 R_world_box = Mat3::Identity();
  std::uint8_t faces = kAllFaces;
  bool inward = false;  // faces point inside: a room seen from within
};

// Illumination baked into the texture of a surface with this normal: a
// soft key light from above, so that adjacent faces of a box differ in
// brightness as they would in a photograph.
double lambert_shade(const Vec3& normal_w);

class Scene {
 public:
  // add_quad multiplies style.shade by lambert_shade(normal). Errors (capacity exceeded, degenerate rectangle) are usage errors: the
  // scene description asked for more than the generator supports.
  Status add_quad(const Quad& quad);
  // Adds the selected faces; each gets texture_seed + face index so faces of
  // one box are textured differently but reproducibly.
  Status add_box(const Box& box, const TextureStyle& style, std::uint64_t texture_seed);

  std::span<const Quad> quads() const { return {quads_.data(), static_cast<std::size_t>(count_)}; }
  int size() const { return count_; }

  // Sky radiance is used for rays that hit nothing (open street scenes).
  bool has_sky = false;

 private:
  std::array<Quad, kMaxPrimitives> quads_{};
  int count_ = 0;
};

// Rotation about the world's vertical (y, pointing down) axis; positive
// angles turn +z towards +x (a right turn seen from above).
Mat3 rotation_about_y(double angle_rad);
Mat3 rotation_about_x(double angle_rad);
Mat3 rotation_about_z(double angle_rad);

}  // namespace uno::synthetic
