// MoeExpert: the mixture of pose experts behind the PoseExpert seam. Per
// pair it runs the geometric expert (expert 0), the pair's correlation
// volume, and the gate on the volume, the newer frame's GRU state and the
// geometric expert's confidence (inliers, ratio, parallax, GRIC's choice);
// the gate's hard argmax picks one expert and only that learned expert
// runs (`all`: every one, for the diagnostics).
//
// A learned expert's 7 outputs are read as T_ref_cur, the newer frame's
// pose in the older frame's camera frame (axis-angle rad, a translation
// direction, log s); the hypothesis is its inverse, X_cur = R X_ref + t,
// with t the unit direction and `scale` = exp(log s). Its inliers are the
// correspondences within the expert threshold of its epipolar geometry
// (Sampson); one that explains fewer than min_inliers, or fewer than half
// the geometric answer's inliers, is not taken and the geometric answer
// stands (counted as a fallback): the gate picks, the geometry vetoes a
// pose that the tracks contradict.
//
// ExpertInput::features must point to a PairEncodings; without it (or
// with invalid encodings) the geometric answer is returned unchanged.
#pragma once

#include <array>
#include <vector>

#include "experts/pose_expert.hpp"
#include "geometry/geometric_expert.hpp"
#include "moe/frame_encodings.hpp"
#include "nn/networks/expert_runner.hpp"
#include "nn/networks/gate_runner.hpp"
#include "uno/expert_usage.hpp"
#include "uno/odometry_config.hpp"

namespace uno::moe {

// What ExpertInput::features points to for the MoE expert.
struct PairEncodings {
  const FrameEncoding* ref = nullptr;
  const FrameEncoding* cur = nullptr;
};

// The last pair's decision.
struct MoeDecision {
  bool gated = false;                 // the gate ran (both encodings were there)
  int chosen = 0;                     // the gate's choice, 0 = geometric
  bool fallback = false;              // a learned choice the tracks contradicted: the geometric answer stands
  nn::LearnedPose learned;            // the chosen learned expert's output (chosen > 0)
  Mat3 R_cur_ref = Mat3::Identity();  // the same as a relative pose
  Vec3 t_cur_ref_unit = Vec3::Zero();
  // `all`: each learned expert's rotation and translation-direction angle to the chosen answer, deg.
  std::array<double, kMaxExperts> rotation_diff_deg{};
  std::array<double, kMaxExperts> direction_diff_deg{};
};

struct MoeOptions {
  ExpertMode mode = ExpertMode::kMoe;
  int learned_experts = 0;  // the first N the gate may pick (0 = all the model has)
  double focal_px = 0.0;    // converts the geometric expert's parallax to the gate's pixels
  // OdometryConfig::learned_inlier_share: the share of the geometric
  // answer's inliers a learned answer must explain to replace it.
  double learned_inlier_share = 0.5;
};

class MoeExpert final : public PoseExpert {
 public:
  // model: borrowed, must outlive the expert.
  Status configure_model(const nn::ModelBundle& model, const nn::TensorDesc& features, const MoeOptions& options);
  Status configure(const ExpertConfig& config) override;
  PoseHypothesis propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) override;

  const MoeDecision& last() const { return decision_; }
  int learned_experts() const { return learned_used_; }

 private:
  int choose(const PairEncodings& pair, const PoseHypothesis& geometric);
  PoseHypothesis learned_hypothesis(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask);
  void compare_all();

  GeometricExpert geometric_;
  nn::LearnedExpertRunner experts_;
  nn::GateRunner gate_;
  MoeOptions options_;
  int learned_used_ = 0;
  ExpertConfig config_;
  MoeDecision decision_;
  std::vector<double> scratch_;               // parallax angles
  std::vector<std::uint8_t> geometric_mask_;  // the geometric answer's inliers, while a learned one is tried
};

// The learned output as the relative pose X_cur = R X_ref + t (see above).
void learned_to_cur_ref(const nn::LearnedPose& pose, Mat3& R_cur_ref, Vec3& t_cur_ref_unit);

}  // namespace uno::moe
