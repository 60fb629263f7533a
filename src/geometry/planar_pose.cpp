#include "geometry/planar_pose.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry/homography_decomposition.hpp"

namespace uno {
namespace {

int count_contradicting(const PlanarMotion& m, std::span<const Vec3> x_ref, std::span<const std::uint8_t> mask,
                        double margin) {
  int count = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) {
    if (mask[i] != 0 && m.n_ref.dot(x_ref[i]) < -margin * x_ref[i].norm()) ++count;
  }
  return count;
}

int count_off_plane_support(const PoseCandidate& pose, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                            std::span<const std::uint8_t> h_mask, double threshold_sq) {
  const Mat3 E = essential_from_pose(pose.R_cur_ref, pose.t_cur_ref);
  int count = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) {
    if (h_mask[i] == 0 && essential_sampson_sq(E, x_ref[i], x_cur[i]) < threshold_sq) ++count;
  }
  return count;
}

}  // namespace

PlanarPose choose_planar_pose(const Mat3& H, std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                              std::span<const std::uint8_t> h_mask, const PlanarPoseParams& params) {
  PlanarPose out;
  int h_inliers = 0;
  for (std::size_t i = 0; i < h_mask.size(); ++i) h_inliers += h_mask[i] != 0 ? 1 : 0;
  if (h_inliers == 0) return out;

  const Mat3 Hn = normalise_homography(H, x_ref, h_mask);
  const PlanarMotions motions = decompose_homography(Hn);
  if (motions.pure_rotation) {
    out.ok = true;
    out.pure_rotation = true;
    out.pose.R_cur_ref = motions.motions[0].R_cur_ref;
    return out;
  }

  int contradicting[kMaxPlanarMotions] = {};
  int fewest = h_inliers;
  for (int k = 0; k < motions.count; ++k) {
    contradicting[k] = count_contradicting(motions.motions[k], x_ref, h_mask, params.visibility_margin);
    fewest = std::min(fewest, contradicting[k]);
  }

  int best_support = -1, second_support = -1;
  Mat3 second_R = Mat3::Identity();
  for (int k = 0; k < motions.count; ++k) {
    const PlanarMotion& m = motions.motions[k];
    if (contradicting[k] > fewest || contradicting[k] > params.max_contradicting_fraction * h_inliers) continue;
    const PoseCandidate pose{m.R_cur_ref, m.t_over_d.normalized()};
    const int support = count_off_plane_support(pose, x_ref, x_cur, h_mask, params.essential_threshold_sq);
    if (support > best_support) {
      if (out.ok) second_R = out.pose.R_cur_ref;
      second_support = best_support;
      best_support = support;
      out.ok = true;
      out.pose = pose;
      out.n_ref = m.n_ref;
      out.translation_over_depth = m.t_over_d.norm();
      out.contradicting = contradicting[k];
      out.off_plane_support = support;
    } else if (support > second_support) {
      second_support = support;
      second_R = m.R_cur_ref;
    }
  }
  if (second_support >= 0) {
    const int lead = best_support - second_support;
    const double two_sigma = 2.0 * std::sqrt(static_cast<double>(best_support + second_support));
    out.ambiguous = lead < params.min_decisive_points || lead < two_sigma ||
                    best_support < params.min_off_plane_fraction * h_inliers;
  }
  if (out.ambiguous) {
    out.alternative_rotation_deg = so3_log(second_R * out.pose.R_cur_ref.transpose()).norm() * 180.0 / std::numbers::pi;
  }
  return out;
}

}  // namespace uno
