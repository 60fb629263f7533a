// A synthetic window for the photometric term's tests and benchmark: K
// keyframes looking at a textured plane (z_world = plane_depth_m; a sum of
// sinusoids of 0.2-1 m wavelength at f = 160 px, finer in proportion to f, u8), rendered by ray casting into
// front-end pyramids (frontend/image_pyramid.hpp), with points selected by
// the back-end's selector at their true inverse depths.
#pragma once

#include <cmath>
#include <cstdlib>
#include <memory>
#include <vector>

#include "backend/bundle_problem.hpp"
#include "backend/photometric_pattern.hpp"
#include "backend/photometric_point_selector.hpp"
#include "core/det_math.hpp"
#include "frontend/image_pyramid.hpp"
#include "uno/camera/camera.hpp"
#include "uno/image.hpp"

namespace uno::test {

struct PhotometricSceneSpec {
  int keyframes = 4;
  int width = 160;
  int height = 120;
  double focal_px = 160.0;
  double plane_depth_m = 4.0;
  double step_m = 0.08;  // sideways between keyframes
  int points_per_keyframe = 32;
  int levels = 3;
};

// f: spatial frequency scale (1: 0.2-1 m wavelengths).
inline double plane_texture(double x_m, double y_m, double f = 1.0) {
  x_m *= f;
  y_m *= f;
  return 128.0 + 40.0 * det_sin(9.0 * x_m + 2.0 * y_m) + 30.0 * det_sin(-3.0 * x_m + 11.0 * y_m + 1.0) +
         20.0 * det_sin(6.0 * x_m - 7.0 * y_m + 2.0);
}

struct PhotometricScene {
  Camera camera;
  std::vector<SE3> T_cam_world;  // truth
  std::vector<std::unique_ptr<ImagePyramid>> pyramids;
  std::vector<PhotometricPoint> points;  // true inverse depths
  double plane_depth_m = 0.0;

  KeyframeImage image(int k, int levels) const {
    KeyframeImage im;
    im.num_levels = levels;
    for (int l = 0; l < levels; ++l)
      im.level[static_cast<std::size_t>(l)] = pyramids[static_cast<std::size_t>(k)]->level(l);
    return im;
  }
};

// Inverse depth along the host's optical axis of the plane point seen at xy.
inline double plane_inv_depth(const SE3& T_cam_world, const Vec2& xy, double plane_depth_m) {
  const SE3 T_world_cam = T_cam_world.inverse();
  const Vec3 d_world = T_world_cam.rotation() * Vec3(xy.x(), xy.y(), 1.0);
  const double s = (plane_depth_m - T_world_cam.translation().z()) / d_world.z();  // depth along the optical axis
  return 1.0 / s;
}

inline PhotometricScene make_photometric_scene(const PhotometricSceneSpec& spec = {}) {
  CameraIntrinsics k;
  k.fx = k.fy = spec.focal_px;
  k.cx = 0.5 * (spec.width - 1);
  k.cy = 0.5 * (spec.height - 1);
  k.width = spec.width;
  k.height = spec.height;
  Result<Camera> camera = Camera::create(k);
  if (!camera.ok()) std::abort();
  PhotometricScene scene{*camera, {}, {}, {}, spec.plane_depth_m};
  Image image(spec.width, spec.height);
  for (int f = 0; f < spec.keyframes; ++f) {
    const Vec3 c_world(spec.step_m * f, 0.3 * spec.step_m * det_sin(1.3 * f), 0.5 * spec.step_m * f);
    const Mat3 R_world_cam = so3_exp(Vec3(0.004 * f, -0.006 * f, 0.003 * f));
    const SE3 T_world_cam(R_world_cam, c_world);
    scene.T_cam_world.push_back(T_world_cam.inverse());
    for (int v = 0; v < spec.height; ++v) {
      for (int u = 0; u < spec.width; ++u) {
        const Vec3 d = R_world_cam * Vec3((u - k.cx) / k.fx, (v - k.cy) / k.fy, 1.0);
        const double t = (spec.plane_depth_m - c_world.z()) / d.z();
        const double value = plane_texture(c_world.x() + t * d.x(), c_world.y() + t * d.y(), spec.focal_px / 160.0);
        image.at(u, v) = static_cast<std::uint8_t>(std::lround(std::fmin(255.0, std::fmax(0.0, value))));
      }
    }
    auto pyramid = std::make_unique<ImagePyramid>();
    if (!pyramid->configure(spec.width, spec.height, spec.levels).ok()) std::abort();
    pyramid->build(image.view());
    std::vector<Vec2> px(static_cast<std::size_t>(spec.points_per_keyframe));
    const int n = select_gradient_pixels(pyramid->level(0), kPatternReachPx << (spec.levels - 1), px);
    for (int i = 0; i < n; ++i) {
      PhotometricPoint point;
      point.host_keyframe = f;
      point.uv_host_px = px[static_cast<std::size_t>(i)];
      if (!scene.camera.undistort(point.uv_host_px, &point.xy_host)) std::abort();
      point.inv_depth_per_m = plane_inv_depth(scene.T_cam_world.back(), point.xy_host, spec.plane_depth_m);
      scene.points.push_back(point);
    }
    scene.pyramids.push_back(std::move(pyramid));
  }
  return scene;
}

// The scene as a problem: keyframes at the truth (0 and 1 held: pose and
// scale gauge), the images, the points; the caller perturbs.
inline void fill_photometric_problem(const PhotometricScene& scene, int levels, BundleProblem* problem) {
  problem->clear();
  for (std::size_t k = 0; k < scene.T_cam_world.size(); ++k) {
    BundleKeyframe keyframe;
    keyframe.T_cam_world = scene.T_cam_world[k];
    keyframe.pose_fixed = k < 2;
    (void)problem->add_keyframe(keyframe);
    problem->set_image(static_cast<int>(k), scene.image(static_cast<int>(k), levels));
  }
  problem->set_scale_gauge({.keyframe_a = -1});
  problem->set_camera(&scene.camera);
  for (const PhotometricPoint& point : scene.points) (void)problem->add_photometric_point(point);
}

}  // namespace uno::test
