// Which world axes the trajectory plot's top view draws.
//
// A top view looks down onto the ground plane, and a trajectory file says
// where the ground is only through its cameras: a camera on a car, a robot
// or in a hand keeps its image's down direction (camera +y) near the
// world's down. When the ground-truth cameras agree on one world axis as
// down (KITTI and uno's shared layout: world y; EuRoC and TUM motion
// capture: world -z) the plot shows the two other axes seen from above;
// otherwise (a camera looking down, a spinning one) the two axes along
// which the ground truth spreads most.
#pragma once

#include <vector>

#include "uno/se3.hpp"

namespace uno {

struct PlotView {
  int axis_h = 0;        // world axis drawn to the right (sign_h = -1: to the left)
  int axis_v = 2;        // world axis drawn upwards
  double sign_h = 1.0;   // -1 mirrors the horizontal axis so the view is from above
  int up_axis = -1;      // the world axis found vertical; -1: chosen by spread
  double up_sign = 1.0;  // +1: up is +up_axis, -1: up is -up_axis
};

// The cameras' mean down direction must lie this close to one world axis
// (cosine) for that axis to count as vertical: within ~35 degrees.
inline constexpr double kMinDownAxisCosine = 0.82;

PlotView choose_plot_view(const std::vector<SE3>& T_world_cam_gt);

}  // namespace uno
