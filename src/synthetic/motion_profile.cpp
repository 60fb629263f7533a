// Names and per-profile constants of the public MotionProfile.
#include <string>

#include "synthetic/motion.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {

const char* to_string(MotionProfile profile) {
  switch (profile) {
    case MotionProfile::kCar: return "car";
    case MotionProfile::kDrone: return "drone";
    case MotionProfile::kHandheld: return "handheld";
    case MotionProfile::kRotation: return "rotation";
  }
  return "unknown";
}

Result<MotionProfile> parse_motion_profile(const std::string& name) {
  for (MotionProfile p :
       {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld, MotionProfile::kRotation}) {
    if (name == to_string(p)) return p;
  }
  return usage_error("unknown motion profile '" + name + "' (expected car, drone, handheld or rotation)");
}

int default_frame_count(MotionProfile profile) { return synthetic::profile_spec(profile).default_frames; }
int max_frame_count(MotionProfile profile) { return synthetic::profile_spec(profile).max_frames; }
int frame_rate_hz(MotionProfile profile) { return synthetic::profile_spec(profile).rate_hz; }

}  // namespace uno
