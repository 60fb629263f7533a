// Over every frame of every default sequence, the camera stays inside its
// scene and looks at surfaces at a reasonable depth (depth-only rendering
// at quarter resolution keeps this fast).
#include <algorithm>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic/motion.hpp"
#include "synthetic/renderer.hpp"
#include "synthetic/scene_builders.hpp"
#include "synthetic_test_util.hpp"

namespace uno::synthetic {
namespace {

constexpr PinholeIntrinsics kQuarter = {125.0, 125.0, 79.5, 59.5, 160, 120};
constexpr double kMinDepthM = 0.5;

struct DepthStats {
  float min_depth = 1e30f;
  float max_depth = 0.0f;
  double min_hit_fraction = 1.0;
};

DepthStats depth_stats(MotionProfile profile) {
  const int frames = default_frame_count(profile);
  Scene scene;
  EXPECT_TRUE(build_profile_scene(profile, frames, 1, &scene).ok());
  const TextureAtlas no_textures;  // render_depth never shades
  auto renderer = Renderer::create(&scene, &no_textures, kQuarter);
  EXPECT_TRUE(renderer.ok());
  std::vector<float> depth(static_cast<std::size_t>(kQuarter.width * kQuarter.height));
  DepthStats stats;
  for (const StampedPose& pose : make_groundtruth(profile, frames)) {
    renderer->render_depth(pose.T_world_cam, depth.data());
    int hits = 0;
    for (float d : depth) {
      if (d > 0.0f) {
        ++hits;
        stats.min_depth = std::min(stats.min_depth, d);
        stats.max_depth = std::max(stats.max_depth, d);
      }
    }
    stats.min_hit_fraction = std::min(stats.min_hit_fraction, static_cast<double>(hits) / depth.size());
  }
  return stats;
}

TEST(SceneCoverage, RoomsAreClosedAndNeverTooClose) {
  for (MotionProfile p : {MotionProfile::kDrone, MotionProfile::kHandheld, MotionProfile::kRotation}) {
    const DepthStats s = depth_stats(p);
    EXPECT_EQ(s.min_hit_fraction, 1.0) << to_string(p) << ": a ray left the room";
    EXPECT_GT(s.min_depth, kMinDepthM) << to_string(p);
    EXPECT_LT(s.max_depth, 15.0) << to_string(p);
  }
}

TEST(SceneCoverage, StreetIsMostlySurfacesAndNeverTooClose) {
  const DepthStats s = depth_stats(MotionProfile::kCar);
  // Sky above the street only: most of every frame is road and buildings.
  EXPECT_GT(s.min_hit_fraction, 0.75);
  EXPECT_LT(s.min_hit_fraction, 1.0);  // but there is sky
  EXPECT_GT(s.min_depth, kMinDepthM);
  EXPECT_LT(s.max_depth, 200.0);  // the street is closed at its end
}

}  // namespace
}  // namespace uno::synthetic
