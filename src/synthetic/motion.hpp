// Motion profiles: the exact camera-to-world pose of each synthetic
// sequence as a smooth function of time (world frame: x right, y down,
// z forward, the camera's OpenCV axes at rest).
//
//   car:      a street canyon along +z, 8-12 m/s with gentle lane weaving,
//             suspension pitch/roll/bounce, camera 1.6 m above the road.
//   drone:    a 10 x 8 x 4 m room, smooth aggressive 6-DoF motion
//             (~1 m/s, rotation rates up to ~60 deg/s about every axis).
//   handheld: an office; slow walking legs between four waypoints with a
//             pure-rotation pan (position bit-identical) at each waypoint.
//   rotation: the drone's room; the camera turns on the spot about every
//             axis (up to ~45 deg/s), its position exactly the room centre:
//             the motion class geometry cannot triangulate.
#pragma once

#include <cstdint>

#include "uno/se3.hpp"
#include "uno/time.hpp"
#include "uno/tools/synthetic.hpp"
#include "uno/trajectory.hpp"

namespace uno::synthetic {

struct ProfileSpec {
  int rate_hz = 0;
  int default_frames = 0;
  int max_frames = 0;  // the scene (street length, texture budget) is sized for at most this
};

const ProfileSpec& profile_spec(MotionProfile profile);

// Exact pose at time t (seconds from the first frame).
SE3 profile_pose(MotionProfile profile, double t_s);

// Time stamp of frame `index`: index / rate, rounded down to whole ns.
TimeNs frame_time_ns(MotionProfile profile, std::uint64_t index);

// Poses of frames 0..frames-1, sampled at their exact times.
Trajectory make_groundtruth(MotionProfile profile, int frames);

// Handheld only: whether time t falls in a pure-rotation (pan) segment.
bool handheld_is_panning(double t_s);

// Camera height above the road in the car profile, metres.
inline constexpr double kCarCameraHeightM = 1.6;

}  // namespace uno::synthetic
