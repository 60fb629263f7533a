#include "vo/pair_edges.hpp"

#include <cmath>
#include <span>

#include "backend/relative_pose_residual.hpp"

namespace uno {
namespace {

constexpr double kRadPerDeg = 3.14159265358979323846 / 180.0;

}  // namespace

Mat6 pair_edge_information(const PoseHypothesis& hypothesis, double translation_norm) {
  Mat6 information = Mat6::Zero();
  if (!hypothesis.answered() || hypothesis.inliers <= 0) return information;
  const double n = static_cast<double>(hypothesis.inliers);
  information.bottomRightCorner<3, 3>() = n * Mat3::Identity();
  const double norm = hypothesis.t_cur_ref.norm();
  if (hypothesis.status != ExpertStatus::kPose || !(translation_norm > 0.0) || !(norm > 0.0)) return information;
  const Vec3 u = hypothesis.t_cur_ref / norm;
  const double parallax_rad = hypothesis.median_parallax_deg * kRadPerDeg;
  const double per_m2 = n * parallax_rad * parallax_rad / (translation_norm * translation_norm);
  information.topLeftCorner<3, 3>() = per_m2 * (Mat3::Identity() - u * u.transpose());
  return information;
}

void PairEdges::configure(const PairEdgeOptions& options, int max_tracks) {
  options_ = options;
  max_tracks_ = max_tracks;
  const auto n = static_cast<std::size_t>(max_tracks);
  xy_i_ = std::make_unique<Vec2[]>(n);
  xy_j_ = std::make_unique<Vec2[]>(n);
  inlier_mask_ = std::make_unique<std::uint8_t[]>(n);
}

// Both id lists ascend: a merge.
int PairEdges::shared_correspondences(const KeyframeWindow& window, const WindowPair& pair) {
  const auto ids_i = window.ids(pair.slot_i);
  const auto ids_j = window.ids(pair.slot_j);
  const auto xy_i = window.xy_norm(pair.slot_i);
  const auto xy_j = window.xy_norm(pair.slot_j);
  int count = 0;
  std::size_t b = 0;
  for (std::size_t a = 0; a < ids_i.size() && count < max_tracks_; ++a) {
    while (b < ids_j.size() && ids_j[b] < ids_i[a]) ++b;
    if (b == ids_j.size()) break;
    if (ids_j[b] != ids_i[a]) continue;
    xy_i_[static_cast<std::size_t>(count)] = xy_i[a];
    xy_j_[static_cast<std::size_t>(count)] = xy_j[b];
    ++count;
  }
  return count;
}

PairEdgeOutcome PairEdges::build(const KeyframeWindow& window, const BundleProblem& problem, const WindowPair& pair,
                                 PoseExpert& expert, const ExpertExtras& extras, RelativePoseEdge* edge) {
  const auto n = static_cast<std::size_t>(shared_correspondences(window, pair));
  ExpertInput input;
  input.ref_frame_index = pair.frame_i;
  input.cur_frame_index = pair.frame_j;
  input.xy_ref = std::span<const Vec2>(xy_i_.get(), n);
  input.xy_cur = std::span<const Vec2>(xy_j_.get(), n);
  input.seed = extras.seed;
  input.features = extras.features;
  const PoseHypothesis hypothesis = expert.propose(input, std::span<std::uint8_t>(inlier_mask_.get(), n));
  if (!hypothesis.answered()) return PairEdgeOutcome::kNoAnswer;

  const SE3& T_i_world = problem.keyframe(pair.slot_i).T_cam_world;
  const SE3& T_j_world = problem.keyframe(pair.slot_j).T_cam_world;
  const SE3 T_j_i_now = T_j_world * T_i_world.inverse();
  const double norm_m = T_j_i_now.translation().norm();
  const double unit = hypothesis.t_cur_ref.norm();
  // Rotation only: the translation stays where the window has it (no
  // information on it below).
  const Vec3 t_m = hypothesis.status == ExpertStatus::kPose && unit > 0.0 ? Vec3(hypothesis.t_cur_ref * (norm_m / unit))
                                                                          : T_j_i_now.translation();
  edge->keyframe_i = pair.slot_i;
  edge->keyframe_j = pair.slot_j;
  edge->T_j_i = SE3(hypothesis.R_cur_ref, t_m);
  const Mat6 information = pair_edge_information(hypothesis, norm_m);
  const Vec6 r = relative_pose_residual(T_i_world, T_j_world, edge->T_j_i);
  // The balanced information is (sigma_n / sigma)^2: chi-square is r' I r / sigma_n^2.
  const double sigma_n2 = options_.pixel_sigma_norm * options_.pixel_sigma_norm;
  if (!(r.dot(information * r) <= options_.gate_chi2 * sigma_n2)) return PairEdgeOutcome::kGated;
  edge->information = options_.weight * information;
  return PairEdgeOutcome::kEdge;
}

}  // namespace uno
