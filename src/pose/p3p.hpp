// P3P: camera pose from three world points and their bearing vectors.
//
// Lambda Twist (Persson & Nordberg, ECCV 2018): the three law-of-cosines
// equations in the depths Lambda = (l1, l2, l3) are combined into two
// homogeneous conics; a degenerate member of their pencil factors into two
// lines through the origin, each of which meets the conics in at most two
// points. No quartic is solved; the depths are Newton-polished and the pose
// follows from aligning the two point triads.
#pragma once

#include "uno/se3.hpp"

namespace uno {

constexpr int kMaxP3pSolutions = 4;

// bearing[i] is the direction of p_world[i] in the camera frame (any
// non-zero length; normalised image points (x, y, 1) are fine). Returns the
// number of solutions written to T_cam_world_out (0 when the world points
// are collinear or the bearings are coplanar, i.e. the problem is degenerate).
int solve_p3p(const Vec3 (&p_world)[3], const Vec3 (&bearing)[3], SE3 (&T_cam_world_out)[kMaxP3pSolutions]);

}  // namespace uno
