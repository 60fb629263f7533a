// OracleExpert: a PoseExpert that answers every edge from ground truth (a
// synthetic sequence's exact poses, uno/synthetic.hpp), with a configurable
// failure pattern and confidence. It lets the odometry's use of an expert,
// and later the gate and the pose graph, be tested without a network and
// without the geometric expert's noise.
//
// The answer is exact: R_cur_ref and the unit t of T_cur_ref =
// T_world_cur^-1 T_world_ref, the scale |t| in metres. The inliers are the
// correspondences that fit the true epipolar geometry within the
// configured threshold (what a perfect RANSAC would keep), and the
// parallax is their median rotation-compensated ray angle.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <vector>

#include "experts/pose_expert.hpp"
#include "uno/trajectory.hpp"

namespace uno::test {

struct OracleBehaviour {
  // Edges whose current frame is earlier than this get kNoAnswer.
  std::uint64_t first_answered_frame = 0;
  // Every fail_period-th call (1-based) gets kNoAnswer; 0: never.
  int fail_period = 0;
  // Answer rotation only (kRotationOnly, no t): the odometry then has no
  // baseline to initialise from.
  bool rotation_only = false;
  double confidence = 1.0;
};

class OracleExpert final : public PoseExpert {
 public:
  // groundtruth: T_world_cam of every frame, indexed by frame index; not
  // owned, outlives the expert.
  OracleExpert(const Trajectory& groundtruth, const OracleBehaviour& behaviour)
      : groundtruth_(groundtruth), behaviour_(behaviour) {}

  Status configure(const ExpertConfig& config) override {
    if (config.max_points < 1) return usage_error("oracle expert: max_points must be >= 1");
    config_ = config;
    angles_rad_.resize(static_cast<std::size_t>(config.max_points));
    ++configures_;
    return ok_status();
  }

  PoseHypothesis propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) override {
    std::fill(inlier_mask.begin(), inlier_mask.end(), 0);
    ++calls_;
    PoseHypothesis out;
    out.points = static_cast<int>(edge.xy_ref.size());
    if (edge.ref_frame_index >= groundtruth_.size() || edge.cur_frame_index >= groundtruth_.size() ||
        edge.xy_ref.size() != edge.xy_cur.size() || edge.xy_ref.size() > angles_rad_.size()) {
      return failure(out, ExpertStatus::kBadInput, "oracle: edge outside the ground truth or the capacity");
    }
    const bool scheduled_failure = behaviour_.fail_period > 0 && calls_ % behaviour_.fail_period == 0;
    if (edge.cur_frame_index < behaviour_.first_answered_frame || scheduled_failure) {
      return failure(out, ExpertStatus::kNoAnswer, "oracle: told to fail");
    }
    const SE3 T_cur_ref = groundtruth_[edge.cur_frame_index].T_world_cam.inverse() *
                          groundtruth_[edge.ref_frame_index].T_world_cam;
    out.R_cur_ref = T_cur_ref.rotation();
    const double scale_m = T_cur_ref.translation().norm();
    const bool moved = scale_m > 0.0;
    const Vec3 t_unit = moved ? Vec3(T_cur_ref.translation() / scale_m) : Vec3::Zero();
    // The correspondences are judged by the true geometry even when the
    // answer leaves the translation out.
    out.inliers = classify(edge, out.R_cur_ref, t_unit, moved, inlier_mask);
    const bool translates = moved && !behaviour_.rotation_only;
    if (translates) out.t_cur_ref = t_unit;
    if (out.inliers < config_.min_inliers) {
      std::fill(inlier_mask.begin(), inlier_mask.end(), 0);
      return failure(out, ExpertStatus::kTooFewInliers, "oracle: too few inliers");
    }
    out.median_parallax_deg = median_parallax_deg(edge, out.R_cur_ref, inlier_mask);
    out.low_parallax = out.median_parallax_deg < config_.min_parallax_deg;
    out.confidence = behaviour_.confidence;
    if (translates) {
      out.status = ExpertStatus::kPose;
      out.model = RelativePoseModel::kEssential;
      out.scale = scale_m;
    } else {
      out.status = ExpertStatus::kRotationOnly;
      out.model = RelativePoseModel::kRotationOnly;
    }
    ++answers_;
    return out;
  }

  int calls() const { return calls_; }
  int answers() const { return answers_; }
  int configures() const { return configures_; }

 private:
  PoseHypothesis failure(PoseHypothesis out, ExpertStatus status, const char* reason) const {
    out.status = status;
    out.model = RelativePoseModel::kFailed;
    out.R_cur_ref = Mat3::Identity();
    out.t_cur_ref = Vec3::Zero();
    out.inliers = 0;
    out.reason = reason;
    return out;
  }

  // Epipolar distance |x_cur . (t x R x_ref)| / |(t x R x_ref)_xy| under the
  // truth; a rotation-only answer measures the rotated point's offset.
  int classify(const ExpertInput& edge, const Mat3& R, const Vec3& t, bool translates,
               std::span<std::uint8_t> inlier_mask) const {
    int inliers = 0;
    for (std::size_t i = 0; i < edge.xy_ref.size(); ++i) {
      const Vec3 x_ref(edge.xy_ref[i].x(), edge.xy_ref[i].y(), 1.0);
      const Vec3 x_cur(edge.xy_cur[i].x(), edge.xy_cur[i].y(), 1.0);
      const Vec3 Rx = R * x_ref;
      double err = 0.0;
      if (translates) {
        const Vec3 line = t.cross(Rx);
        err = std::abs(x_cur.dot(line)) / std::max(line.head<2>().norm(), 1e-12);
      } else {
        err = (Rx.head<2>() / Rx.z() - edge.xy_cur[i]).norm();
      }
      if (err > config_.inlier_threshold_norm) continue;
      inlier_mask[i] = 1;
      ++inliers;
    }
    return inliers;
  }

  double median_parallax_deg(const ExpertInput& edge, const Mat3& R, std::span<const std::uint8_t> inlier_mask) {
    std::size_t m = 0;
    for (std::size_t i = 0; i < edge.xy_ref.size(); ++i) {
      if (inlier_mask[i] == 0) continue;
      const Vec3 a = R * Vec3(edge.xy_ref[i].x(), edge.xy_ref[i].y(), 1.0);
      const Vec3 b(edge.xy_cur[i].x(), edge.xy_cur[i].y(), 1.0);
      angles_rad_[m++] = std::atan2(a.cross(b).norm(), a.dot(b));
    }
    if (m == 0) return 0.0;
    const auto mid = angles_rad_.begin() + static_cast<std::ptrdiff_t>(m / 2);
    std::nth_element(angles_rad_.begin(), mid, angles_rad_.begin() + static_cast<std::ptrdiff_t>(m));
    return *mid * 180.0 / std::numbers::pi;
  }

  const Trajectory& groundtruth_;
  OracleBehaviour behaviour_;
  ExpertConfig config_;
  std::vector<double> angles_rad_;
  int calls_ = 0;
  int answers_ = 0;
  int configures_ = 0;
};

}  // namespace uno::test
