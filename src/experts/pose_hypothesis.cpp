#include "experts/pose_hypothesis.hpp"

namespace uno {

const char* to_string(RelativePoseModel model) {
  switch (model) {
    case RelativePoseModel::kEssential: return "essential";
    case RelativePoseModel::kHomography: return "homography";
    case RelativePoseModel::kRotationOnly: return "rotation-only";
    case RelativePoseModel::kFailed: return "failed";
  }
  return "unknown";
}

const char* to_string(ExpertStatus status) {
  switch (status) {
    case ExpertStatus::kPose: return "pose";
    case ExpertStatus::kRotationOnly: return "rotation-only";
    case ExpertStatus::kNotConfigured: return "not-configured";
    case ExpertStatus::kBadInput: return "bad-input";
    case ExpertStatus::kTooFewPoints: return "too-few-points";
    case ExpertStatus::kTooFewInliers: return "too-few-inliers";
    case ExpertStatus::kDegenerate: return "degenerate";
    case ExpertStatus::kAmbiguousPlane: return "ambiguous-plane";
    case ExpertStatus::kNoPlanarDecomposition: return "no-planar-decomposition";
    case ExpertStatus::kCheirality: return "cheirality";
    case ExpertStatus::kNoAnswer: return "no-answer";
  }
  return "unknown";
}

}  // namespace uno
