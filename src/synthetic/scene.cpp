#include "synthetic/scene.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "synthetic/det_math.hpp"

namespace uno::synthetic {

namespace {
constexpr double kAmbient = 0.65;
constexpr double kDiffuse = 0.4;
}  // namespace

double lambert_shade(const Vec3& normal_w) {
  // Towards the light: above, a little right of and behind the usual viewing
  // direction (+z), so that faces turned to the camera are lit.
  const Vec3 to_light = Vec3(0.35, -1.0, -0.45).normalized();
  return kAmbient + kDiffuse * std::max(0.0, normal_w.dot(to_light));
}

Status Scene::add_quad(const Quad& quad) {
  if (count_ >= kMaxPrimitives) {
    return usage_error("synthetic scene: more than kMaxPrimitives = " + std::to_string(kMaxPrimitives) +
                       " rectangles (sequence too long for the generator)");
  }
  if (!(quad.size_s_m > 0.0) || !(quad.size_t_m > 0.0) || !(quad.style.texel_m > 0.0)) {
    return usage_error("synthetic scene: degenerate rectangle or texel size");
  }
  Quad& stored = quads_[static_cast<std::size_t>(count_++)];
  stored = quad;
  stored.style.shade *= lambert_shade(quad.normal_w());
  return ok_status();
}

namespace {

// Tangent axes (s, t) of a box face in the box frame with s x t = outward
// normal, and the axes' indices for the half extents.
struct FaceFrame {
  int normal_axis;
  double normal_sign;
  int s_axis;
  int t_axis;
};

// Order matches the BoxFace bits. Each (s, t) pair is chosen so that
// e_s x e_t = sign * e_normal.
constexpr std::array<FaceFrame, 6> kFaceFrames = {{
    {0, +1.0, 1, 2},  // +x: y x z = +x
    {0, -1.0, 2, 1},  // -x: z x y = -x
    {1, +1.0, 2, 0},  // +y: z x x = +y
    {1, -1.0, 0, 2},  // -y: x x z = -y
    {2, +1.0, 0, 1},  // +z: x x y = +z
    {2, -1.0, 1, 0},  // -z: y x x = -z
}};

}  // namespace

Status Scene::add_box(const Box& box, const TextureStyle& style, std::uint64_t texture_seed) {
  for (int f = 0; f < 6; ++f) {
    if ((box.faces & (1u << f)) == 0) continue;
    const FaceFrame& ff = kFaceFrames[static_cast<std::size_t>(f)];
    const Vec3 e_n = Mat3::Identity().col(ff.normal_axis) * ff.normal_sign;
    Vec3 e_s = Mat3::Identity().col(ff.s_axis);
    const Vec3 e_t = Mat3::Identity().col(ff.t_axis);
    const double h_n = box.half_extent_m[ff.normal_axis];
    const double h_s = box.half_extent_m[ff.s_axis];
    const double h_t = box.half_extent_m[ff.t_axis];
    // An inward face is the outward one seen from inside: flip s so that the
    // normal s x t flips, and start the rectangle at the other s end.
    Vec3 origin_box = e_n * h_n - e_s * h_s - e_t * h_t;
    if (box.inward) {
      origin_box = e_n * h_n + e_s * h_s - e_t * h_t;
      e_s = -e_s;
    }
    Quad quad;
    quad.origin_w = box.center_w + box.R_world_box * origin_box;
    quad.axis_s_w = box.R_world_box * e_s;
    quad.axis_t_w = box.R_world_box * e_t;
    quad.size_s_m = 2.0 * h_s;
    quad.size_t_m = 2.0 * h_t;
    quad.style = style;
    quad.texture_seed = texture_seed + static_cast<std::uint64_t>(f);
    UNO_TRY(add_quad(quad));
  }
  return ok_status();
}

Mat3 rotation_about_y(double angle_rad) {
  double s, c;
  det_sincos(angle_rad, &s, &c);
  Mat3 R;
  R << c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c;
  return R;
}

Mat3 rotation_about_x(double angle_rad) {
  double s, c;
  det_sincos(angle_rad, &s, &c);
  Mat3 R;
  R << 1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c;
  return R;
}

Mat3 rotation_about_z(double angle_rad) {
  double s, c;
  det_sincos(angle_rad, &s, &c);
  Mat3 R;
  R << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return R;
}

}  // namespace uno::synthetic
