// GeometricExpert: the geometric pose expert of one frame pair. Five-point
// essential RANSAC and 4-point homography RANSAC on the same
// correspondences, each refined; GRIC (Torr) picks between E and H, then
// between the winner and a pure rotation; too little parallax degrades to a
// rotation-only answer; too little support or an ambiguous plane fails with
// a typed status and a reason.
//
// All buffers are allocated by configure(); estimate() does not allocate and
// is a pure function of (inputs, seed): same call, same bits.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "core/prng.hpp"
#include "experts/pose_expert.hpp"
#include "geometry/capacity.hpp"
#include "geometry/essential.hpp"
#include "geometry/ransac.hpp"
#include "geometry/relative_pose.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno {

class GeometricExpert final : public PoseExpert {
 public:
  // max_points in [1, kMaxGeometryPoints]; params are validated.
  Status configure(int max_points, const RelativePoseParams& params);
  // PoseExpert: the config's knobs over RelativePoseParams' defaults.
  Status configure(const ExpertConfig& config) override;

  // xy are normalised image-plane points (x/z, y/z) of the same tracks in
  // the reference and the current frame. inlier_mask must hold at least
  // xy_ref.size() entries; it is zeroed, then set to 1 for the inliers of the
  // returned model.
  RelativePose estimate(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur, std::uint64_t seed,
                        std::span<std::uint8_t> inlier_mask);
  // PoseExpert: estimate() on the edge's correspondences and seed.
  PoseHypothesis propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) override;

  const RelativePoseParams& params() const { return params_; }
  int capacity() const { return capacity_; }

 private:
  // The fit stage's output (geometric_expert_fit.cpp): E's pose and H,
  // with their inlier counts (masks and errors in the member buffers).
  struct Fits {
    PoseCandidate e_pose;
    int e_inliers = 0;
    Mat3 H = Mat3::Identity();
    int h_inliers = 0;
  };
  struct Selection;
  std::optional<RelativePose> check_input(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur,
                                          std::span<const std::uint8_t> inlier_mask);
  bool load(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur);
  RelativePose estimate_loaded(int n, std::uint64_t seed, std::span<std::uint8_t> inlier_mask);
  Fits fit_models(int n, std::uint64_t seed);
  void fit_essential(int n, std::uint64_t seed, Fits* fits);
  void fit_homography(int n, std::uint64_t seed, Fits* fits);
  RansacParams ransac_params(double threshold_sq) const;
  Selection select_model(const Fits& fits, int n, int min_support);
  double noise_sigma(int n, bool e_ok);
  std::optional<RelativePose> decide_rotation(const Selection& sel, std::span<std::uint8_t> inlier_mask, Mat3* R_rot);
  std::optional<RelativePose> decide_planar(const Fits& fits, const Selection& sel, const Mat3& R_rot,
                                            std::span<std::uint8_t> inlier_mask);
  RelativePose decide_essential(const Fits& fits, const Selection& sel, const char* fallback,
                                std::span<std::uint8_t> inlier_mask);
  RelativePose pose_answer(RelativePoseModel model, const PoseCandidate& pose, int inliers, double parallax_deg,
                           const Selection& sel, const char* reason, std::span<std::uint8_t> inlier_mask) const;
  RelativePose rotation_only(const Selection& sel, const Mat3& R, double parallax_deg, const char* why,
                             std::span<std::uint8_t> inlier_mask) const;
  double median_parallax_deg(const Mat3& R_cur_ref, std::span<const std::uint8_t> mask);
  double parallax_trust(double parallax_deg) const;
  RelativePose failed(ExpertStatus status, const char* reason);
  const char* format_reason(const char* format, ...) __attribute__((format(printf, 2, 3)));

  static constexpr int kReasonCapacity = 128;
  // 95 % quantiles of chi^2 with 1 and 2 degrees of freedom: the essential
  // Sampson error has one, the homography's two. The threshold is read as
  // the essential one; sigma follows from it.
  static constexpr double kChi2Dof1 = 3.841;
  static constexpr double kChi2Dof2 = 5.991;
  // Refinement runs on the points within kRefineGate thresholds (and in
  // front of both cameras), under a Cauchy loss of one threshold: a hard
  // 1-threshold set chosen around the RANSAC model would keep confirming
  // that model's bias, and outliers that happen to sit near it would pull
  // further. Model selection counts coverage within the same gate.
  static constexpr double kRefineGate = 2.0;
  // H inliers >= this share of E inliers: treat the scene as planar.
  static constexpr double kPlanarCoverage = 0.9;

  RelativePoseParams params_;
  int capacity_ = 0;
  std::vector<Vec3> x_ref_, x_cur_;  // homogeneous (x, y, 1)
  std::vector<std::uint8_t> mask_e_, mask_h_, mask_union_;
  std::vector<double> err2_e_, err2_h_, err2_r_, scratch_;  // squared Sampson errors of E, H, rotation
  char reason_[kReasonCapacity] = {};
};

}  // namespace uno
