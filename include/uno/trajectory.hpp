// Trajectory: timestamped camera-to-world poses, as read from or written to
// a file. An offline container (evaluation, ground truth); the real-time
// path writes through a PoseSink instead.
#pragma once

#include <vector>

#include "uno/se3.hpp"
#include "uno/time.hpp"

namespace uno {

struct StampedPose {
  TimeNs t_ns = 0;
  SE3 T_world_cam;
};

using Trajectory = std::vector<StampedPose>;

}  // namespace uno
