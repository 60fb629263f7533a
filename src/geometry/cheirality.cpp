#include "geometry/cheirality.hpp"

#include "geometry/triangulation.hpp"

namespace uno {

bool in_front_of_both(const Mat3& R_cur_ref, const Vec3& t_cur_ref, const Vec3& x_ref, const Vec3& x_cur) {
  const RayDepths d = triangulate_depths(R_cur_ref, t_cur_ref, x_ref, x_cur);
  return d.parallel || (d.depth_ref > 0 && d.depth_cur > 0);
}

int count_in_front(const PoseCandidate& pose, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                   std::span<const std::uint8_t> mask) {
  int count = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) {
    if (mask[i] != 0 && in_front_of_both(pose.R_cur_ref, pose.t_cur_ref, x_ref[i], x_cur[i])) ++count;
  }
  return count;
}

CheiralChoice choose_essential_pose(const Mat3& E, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                    std::span<const std::uint8_t> mask) {
  const auto candidates = decompose_essential(E);
  CheiralChoice best;
  best.in_front = -1;
  for (const PoseCandidate& c : candidates) {
    int strictly = 0;
    for (std::size_t i = 0; i < x_ref.size(); ++i) {
      if (mask[i] == 0) continue;
      const RayDepths d = triangulate_depths(c.R_cur_ref, c.t_cur_ref, x_ref[i], x_cur[i]);
      if (!d.parallel && d.depth_ref > 0 && d.depth_cur > 0) ++strictly;
    }
    if (strictly > best.in_front) {
      best.pose = c;
      best.in_front = strictly;
    }
  }
  return best;
}

int keep_in_front(const PoseCandidate& pose, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                  std::span<std::uint8_t> mask) {
  int count = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) {
    if (mask[i] == 0) continue;
    mask[i] = in_front_of_both(pose.R_cur_ref, pose.t_cur_ref, x_ref[i], x_cur[i]) ? 1 : 0;
    count += mask[i];
  }
  return count;
}

}  // namespace uno
