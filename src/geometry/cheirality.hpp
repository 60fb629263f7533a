// Cheirality: a correspondence is only explained by a pose if its point
// lies in front of both cameras. Picks among the four decompositions of E
// and prunes inliers that a pose places behind a camera.
#pragma once

#include <cstdint>
#include <span>

#include "geometry/essential.hpp"

namespace uno {

// Nearly parallel rays (points at infinity) count as in front: they carry
// rotation but no depth, and no evidence against the pose.
bool in_front_of_both(const Mat3& R_cur_ref, const Vec3& t_cur_ref, const Vec3& x_ref, const Vec3& x_cur);

// Masked points in front of both cameras under (R, t).
int count_in_front(const PoseCandidate& pose, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                   std::span<const std::uint8_t> mask);

struct CheiralChoice {
  PoseCandidate pose;
  int in_front = 0;
};

// The decomposition of E with the most masked points in front (strictly
// triangulated ones, so that points at infinity cannot decide the sign).
CheiralChoice choose_essential_pose(const Mat3& E, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                    std::span<const std::uint8_t> mask);

// Clears mask[i] for points behind either camera; returns the count left.
int keep_in_front(const PoseCandidate& pose, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                  std::span<std::uint8_t> mask);

}  // namespace uno
