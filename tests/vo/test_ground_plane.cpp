// GroundPlane: the camera's height above the landmarks of the road ahead,
// in the map's units, robust to landmarks off the ground.
#include <cmath>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "vo/ground_plane.hpp"

namespace uno {
namespace {

// Landmarks on a road `height` below the camera (optical y down) and, if
// asked, on a wall close to the right (some of it below the camera, where
// the road is looked for); the camera at T_world_cam.
TrackSet scene(double height, int road, int wall, const SE3& T_world_cam, double tilt_rad = 0.0) {
  TrackSet tracks;
  tracks.configure(road + wall);
  Prng rng(7);
  const Mat3 R_tilt = Eigen::AngleAxisd(tilt_rad, Vec3::UnitZ()).toRotationMatrix();
  for (int i = 0; i < road + wall; ++i) {
    const double z = 4.0 + 20.0 * rng.uniform01();
    Vec3 p_cam = i < road ? Vec3(-3.0 + 6.0 * rng.uniform01(), height, z) : Vec3(1.5, 0.2 + 0.5 * rng.uniform01(), z);
    if (i < road) p_cam = R_tilt * p_cam;
    tracks.add(static_cast<std::uint32_t>(i), Vec2f::Zero(), Vec2::Zero(), TrackOrigin{});
    tracks.set_point(i, T_world_cam * p_cam, 5.0);
  }
  return tracks;
}

TEST(GroundPlane, HeightOfTheRoadAheadDespiteAWall) {
  const SE3 T_world_cam(Eigen::AngleAxisd(0.4, Vec3::UnitY()).toRotationMatrix(), Vec3(3.0, -1.0, 7.0));
  GroundPlane ground;
  ground.configure(200);
  const TrackSet tracks = scene(0.8, 60, 60, T_world_cam);
  EXPECT_NEAR(ground.camera_height(tracks, T_world_cam, 1), 0.8, 1e-9);
}

TEST(GroundPlane, NoHeightFromTooFewPointsOrASteepPlane) {
  GroundPlane ground;
  ground.configure(200);
  EXPECT_TRUE(std::isnan(ground.camera_height(scene(1.0, GroundPlane::kMinPoints - 1, 40, SE3()), SE3(), 1)));
  // A "ground" tilted 30 degrees about the optical axis is a slope or a wall, not the road under the camera.
  EXPECT_TRUE(std::isnan(ground.camera_height(scene(1.0, 60, 0, SE3(), 0.52), SE3(), 1)));
  EXPECT_NEAR(ground.camera_height(scene(1.0, 60, 0, SE3(), 0.1), SE3(), 1), 1.0, 1e-9);  // tilted, same distance
}

}  // namespace
}  // namespace uno
