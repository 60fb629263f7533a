#include "synthetic/scene_builders.hpp"

#include <algorithm>

#include "synthetic/motion.hpp"

namespace uno::synthetic {
namespace {

// How far the car's street extends beyond the last camera position: further
// than anything the camera resolves, then a building closes it.
constexpr double kStreetLookaheadM = 70.0;

}  // namespace

Status build_profile_scene(MotionProfile profile, int frames, std::uint64_t seed, Scene* scene) {
  switch (profile) {
    case MotionProfile::kCar: {
      const Trajectory drive = make_groundtruth(profile, std::max(frames, profile_spec(profile).default_frames));
      double last_z = 0.0;
      for (const StampedPose& p : drive) last_z = std::max(last_z, p.T_world_cam.translation().z());
      return build_car_scene(seed, last_z + kStreetLookaheadM, scene);
    }
    case MotionProfile::kDrone:
    case MotionProfile::kRotation: return build_drone_scene(seed, scene);
    case MotionProfile::kHandheld: return build_handheld_scene(seed, scene);
  }
  return usage_error("synthetic: unknown motion profile");
}

}  // namespace uno::synthetic
