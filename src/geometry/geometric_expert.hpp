// GeometricExpert: the geometric pose decoder of one frame pair. Five-point
// essential RANSAC and 4-point homography RANSAC on the same
// correspondences, each refined; GRIC (Torr) picks between E and H, then
// between the winner and a pure rotation; too little parallax degrades to a
// rotation-only answer; too little support or an ambiguous plane fails with
// a reason.
//
// All buffers are allocated by configure(); estimate() does not allocate and
// is a pure function of (inputs, seed): same call, same bits.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "geometry/capacity.hpp"
#include "geometry/relative_pose.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno {

class GeometricExpert {
 public:
  // max_points in [1, kMaxGeometryPoints]; params are validated.
  Status configure(int max_points, const RelativePoseParams& params);

  // xy are normalised image-plane points (x/z, y/z) of the same tracks in
  // the reference and the current frame. inlier_mask must hold at least
  // xy_ref.size() entries; it is zeroed, then set to 1 for the inliers of the
  // returned model.
  RelativePose estimate(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur, std::uint64_t seed,
                        std::span<std::uint8_t> inlier_mask);

  const RelativePoseParams& params() const { return params_; }
  int capacity() const { return capacity_; }

 private:
  struct Fits;
  bool load(std::span<const Vec2> xy_ref, std::span<const Vec2> xy_cur);
  Fits fit_models(int n, std::uint64_t seed);
  double median_parallax_deg(const Mat3& R_cur_ref, std::span<const std::uint8_t> mask);
  RelativePose rotation_only(int n, std::span<const std::uint8_t> support, std::span<std::uint8_t> inlier_mask);
  RelativePose failed(const char* reason);
  const char* format_reason(const char* format, ...) __attribute__((format(printf, 2, 3)));

  static constexpr int kReasonCapacity = 128;

  RelativePoseParams params_;
  int capacity_ = 0;
  std::vector<Vec3> x_ref_, x_cur_;  // homogeneous (x, y, 1)
  std::vector<std::uint8_t> mask_e_, mask_h_, mask_union_;
  std::vector<double> err2_e_, err2_h_, err2_r_, scratch_;  // squared Sampson errors of E, H, rotation
  char reason_[kReasonCapacity] = {};
};

}  // namespace uno
