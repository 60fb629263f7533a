// The ray caster on hand-built scenes whose depth and coverage are known in
// closed form.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic/renderer.hpp"
#include "synthetic/scene.hpp"
#include "synthetic/texture_atlas.hpp"

namespace uno::synthetic {
namespace {

constexpr PinholeIntrinsics kK = {100.0, 100.0, 31.5, 23.5, 64, 48};

// A square of side 2 * half centred at p, visible from the side of
// `towards_viewer` (the quad's normal).
Quad square(const Vec3& p, const Vec3& towards_viewer, double half, const TextureStyle& style) {
  const Vec3 n = towards_viewer.normalized();
  const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  const Vec3 s = (helper - helper.dot(n) * n).normalized();
  const Vec3 t = n.cross(s);  // s x t = s x (n x s) = n
  Quad q;
  q.axis_s_w = s;
  q.axis_t_w = t;
  q.origin_w = p - half * s - half * t;
  q.size_s_m = q.size_t_m = 2.0 * half;
  q.style = style;
  q.texture_seed = 7;
  return q;
}

// Flat grey: no noise, no shapes. Where the grey value matters, the texel
// is made fine enough that the detail tile stays off (footprint > texel).
TextureStyle flat(double grey, double texel_m = 0.05) {
  TextureStyle s;
  s.texel_m = texel_m;
  s.base_grey = grey;
  s.noise_amplitude = 0.0;
  s.grain_amplitude = 0.0;
  s.shape_coverage = 0.0;
  return s;
}

struct Rendered {
  Image image;
  std::vector<float> depth;
};

Rendered render(const Scene& scene, const SE3& T_world_cam = SE3()) {
  auto atlas = TextureAtlas::build(scene, 3);
  EXPECT_TRUE(atlas.ok());
  auto renderer = Renderer::create(&scene, &*atlas, kK);
  EXPECT_TRUE(renderer.ok());
  Rendered r;
  r.depth.assign(static_cast<std::size_t>(kK.width * kK.height), -1.0f);
  renderer->render(T_world_cam, &r.image, r.depth.data());
  return r;
}

float depth_at(const Rendered& r, int x, int y) { return r.depth[static_cast<std::size_t>(y * kK.width + x)]; }

TEST(Renderer, FrontoParallelWallHasConstantDepth) {
  Scene scene;
  ASSERT_TRUE(scene.add_quad(square(Vec3(0, 0, 3), -Vec3::UnitZ(), 10.0, flat(120))).ok());
  const Rendered r = render(scene);
  for (int y = 0; y < kK.height; ++y) {
    for (int x = 0; x < kK.width; ++x) ASSERT_FLOAT_EQ(depth_at(r, x, y), 3.0f) << x << "," << y;
  }
}

TEST(Renderer, TiltedWallDepthIsTheRayPlaneIntersection) {
  // A wall through p with normal n, seen from a camera that is itself
  // rotated and translated: depth is z in the camera frame.
  const Vec3 p(0.5, -0.2, 4.0);
  const Vec3 n = Vec3(0.3, -0.2, -1.0).normalized();
  Scene scene;
  ASSERT_TRUE(scene.add_quad(square(p, n, 20.0, flat(120))).ok());
  const SE3 T_world_cam(rotation_about_y(0.1) * rotation_about_x(-0.05), Vec3(0.2, 0.1, -0.3));
  const Rendered r = render(scene, T_world_cam);
  for (int y = 0; y < kK.height; ++y) {
    for (int x = 0; x < kK.width; ++x) {
      const Vec3 d_c((x - kK.cx) / kK.fx, (y - kK.cy) / kK.fy, 1.0);
      const Vec3 d_w = T_world_cam.rotation() * d_c;
      const double lambda = n.dot(p - T_world_cam.translation()) / n.dot(d_w);
      ASSERT_NEAR(depth_at(r, x, y), lambda, 1e-6 * lambda) << x << "," << y;
    }
  }
}

TEST(Renderer, NearerSurfacesOccludeAndBackFacesAreInvisible) {
  Scene scene;
  ASSERT_TRUE(scene.add_quad(square(Vec3(0, 0, 5), -Vec3::UnitZ(), 10.0, flat(200))).ok());
  ASSERT_TRUE(scene.add_quad(square(Vec3(0, 0, 2), -Vec3::UnitZ(), 0.1, flat(40))).ok());
  // Faces away from the camera and covers the whole view: must not be seen.
  ASSERT_TRUE(scene.add_quad(square(Vec3(0, 0, 1), Vec3::UnitZ(), 10.0, flat(90))).ok());
  const Rendered r = render(scene);
  // The small square spans +-0.1 m at 2 m: +-5 px around the centre.
  EXPECT_FLOAT_EQ(depth_at(r, 31, 23), 2.0f);
  EXPECT_FLOAT_EQ(depth_at(r, 28, 20), 2.0f);
  EXPECT_FLOAT_EQ(depth_at(r, 0, 0), 5.0f);
  EXPECT_FLOAT_EQ(depth_at(r, 63, 47), 5.0f);
  EXPECT_FLOAT_EQ(depth_at(r, 31, 30), 5.0f);
  EXPECT_LT(r.image.at(31, 23), 60);
  EXPECT_GT(r.image.at(5, 5), 150);
}

TEST(Renderer, RaysThatMissEverythingHaveNoDepth) {
  Scene scene;
  scene.has_sky = true;
  // A square filling only the left part of the view.
  ASSERT_TRUE(scene.add_quad(square(Vec3(-1.0, 0, 2), -Vec3::UnitZ(), 0.5, flat(60))).ok());
  const Rendered r = render(scene);
  EXPECT_FLOAT_EQ(depth_at(r, 2, 23), 2.0f);
  EXPECT_EQ(depth_at(r, 60, 23), 0.0f);
  EXPECT_GT(r.image.at(60, 23), 150);  // sky is bright
}

TEST(Renderer, GeometricEdgesAreAntiAliasedBySupersampling) {
  // A wall edge at u = 31.75: pixel 31 is fully wall, pixel 32 has one of
  // its four rotated-grid samples (u + 0.125 - 0.25 = 31.625) on the wall.
  Scene scene;
  scene.has_sky = true;
  const double depth = 2.0;
  const double edge_x_m = (31.75 - kK.cx) / kK.fx * depth;
  Quad wall = square(Vec3(edge_x_m - 5.0, 0, depth), -Vec3::UnitZ(), 5.0, flat(40, 0.01));
  ASSERT_TRUE(scene.add_quad(wall).ok());
  const Rendered r = render(scene);
  const int y = 20;
  const double wall_grey = r.image.at(20, y);
  const double sky_grey = r.image.at(34, y);
  EXPECT_EQ(r.image.at(31, y), wall_grey);
  EXPECT_GT(sky_grey - wall_grey, 100.0);
  EXPECT_NEAR(r.image.at(32, y), 0.25 * wall_grey + 0.75 * sky_grey, 2.0);
  EXPECT_NEAR(r.image.at(33, y), sky_grey, 1.0);
}

TEST(Renderer, TextureIsAnchoredToTheSurface) {
  // Moving the camera parallel to a textured wall by exactly one pixel's
  // footprint shifts the image by one pixel.
  Scene scene;
  TextureStyle style;
  style.texel_m = 0.01;
  ASSERT_TRUE(scene.add_quad(square(Vec3(0, 0, 2), -Vec3::UnitZ(), 3.0, style)).ok());
  const Rendered a = render(scene);
  const Rendered b = render(scene, SE3(Mat3::Identity(), Vec3(2.0 / kK.fx, 0, 0)));
  double diff_shifted = 0, diff_same = 0;
  int n = 0;
  for (int y = 0; y < kK.height; ++y) {
    for (int x = 0; x + 1 < kK.width; ++x, ++n) {
      diff_shifted += std::abs(a.image.at(x + 1, y) - b.image.at(x, y));
      diff_same += std::abs(a.image.at(x, y) - b.image.at(x, y));
    }
  }
  EXPECT_LT(diff_shifted / n, 1.0);
  EXPECT_GT(diff_same / n, 5.0);
}

TEST(Renderer, RejectsBadIntrinsics) {
  Scene scene;
  TextureAtlas atlas;
  PinholeIntrinsics k = kK;
  k.fx = 0;
  EXPECT_FALSE(Renderer::create(&scene, &atlas, k).ok());
  k = kK;
  k.width = 0;
  EXPECT_FALSE(Renderer::create(&scene, &atlas, k).ok());
}

TEST(Scene, CapacityAndDegenerateQuadsAreUsageErrors) {
  Scene scene;
  Quad q = square(Vec3(0, 0, 2), -Vec3::UnitZ(), 1.0, flat(100));
  for (int i = 0; i < kMaxPrimitives; ++i) ASSERT_TRUE(scene.add_quad(q).ok());
  const Status full = scene.add_quad(q);
  ASSERT_FALSE(full.ok());
  EXPECT_EQ(full.error().code, ErrorCode::kUsage);
  Scene other;
  q.size_s_m = 0.0;
  EXPECT_FALSE(other.add_quad(q).ok());
}

TEST(Scene, BoxFacesPointOutwardOrInward) {
  Box box;
  box.center_w = Vec3(1, 2, 3);
  box.half_extent_m = Vec3(0.5, 1.0, 2.0);
  box.R_world_box = rotation_about_y(0.3);
  for (bool inward : {false, true}) {
    box.inward = inward;
    Scene scene;
    ASSERT_TRUE(scene.add_box(box, flat(100), 1).ok());
    ASSERT_EQ(scene.size(), 6);
    for (const Quad& q : scene.quads()) {
      // The face centre lies on the box surface; its normal points away
      // from (outward) or towards (inward) the box centre.
      const Vec3 centre = q.point_w(0.5 * q.size_s_m, 0.5 * q.size_t_m);
      const Vec3 out = centre - box.center_w;
      EXPECT_GT(inward ? -q.normal_w().dot(out) : q.normal_w().dot(out), 0.4);
      EXPECT_NEAR(q.axis_s_w.dot(q.axis_t_w), 0.0, 1e-12);
      EXPECT_NEAR(q.normal_w().norm(), 1.0, 1e-12);
      // Both far corners are box corners: |local coordinates| = half extents.
      for (const Vec3& corner : {q.origin_w, q.point_w(q.size_s_m, q.size_t_m)}) {
        const Vec3 local = box.R_world_box.transpose() * (corner - box.center_w);
        EXPECT_TRUE(local.cwiseAbs().isApprox(box.half_extent_m, 1e-12)) << local.transpose();
      }
    }
  }
}

}  // namespace
}  // namespace uno::synthetic
