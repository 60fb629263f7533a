// PoseExpert: the seam between the odometry and whatever proposes the
// relative pose of a frame pair: the geometric expert (five-point /
// homography RANSAC, geometry/geometric_expert.hpp), the mixture of experts
// that wraps it with the learned decoders and the gate (UNO.md, sections
// 3-4; moe/moe_expert.hpp), and the tests' oracle
// (tests/support/oracle_expert.hpp).
//
// Lifecycle: configure() once, before the first frame (it may allocate);
// propose() on the real-time path, which must not allocate or throw and
// must be a pure function of its input (same edge, same seed: same bits).
#pragma once

#include <cstdint>
#include <span>

#include "experts/pose_hypothesis.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno {

// What the odometry asks of every expert; each maps it onto its own knobs.
struct ExpertConfig {
  int max_points = 0;                    // most correspondences one propose() gets
  double inlier_threshold_norm = 0.002;  // reprojection noise bound, normalised units (px / focal)
  int min_inliers = 20;                  // fewer: no answer
  double min_parallax_deg = 1.0;         // median ray angle below this: rotation only
};

// One edge of the pose graph: two frames and their correspondences.
struct ExpertInput {
  std::uint64_t ref_frame_index = 0;
  std::uint64_t cur_frame_index = 0;
  // Normalised image-plane points (x/z, y/z) of the same tracks in the
  // reference and the current frame, equal lengths.
  std::span<const Vec2> xy_ref;
  std::span<const Vec2> xy_cur;
  std::uint64_t seed = 0;  // for an expert that draws random samples (RANSAC)
  // The learned experts' per-frame features (encoder map, GRU state) of the
  // two frames, owned by the caller: the MoE expert reads a
  // moe::PairEncodings (src/moe/moe_expert.hpp); nullptr without a model.
  const void* features = nullptr;
};

class PoseExpert {
 public:
  virtual ~PoseExpert() = default;

  virtual Status configure(const ExpertConfig& config) = 0;

  // inlier_mask must hold at least xy_ref.size() entries; it is zeroed, then
  // set to 1 for the correspondences the answer explains (those the
  // odometry may triangulate).
  virtual PoseHypothesis propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) = 0;
};

}  // namespace uno
