// The masked correspondences a two-view refinement fits (essential_refinement,
// homography_refinement) and the Cauchy loss on each one's squared residual,
// so that both refinements weigh their residuals alike.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/det_math.hpp"
#include "uno/se3.hpp"

namespace uno {

class RobustCorrespondences {
 public:
  // Fits the pairs (x_ref[i], x_cur[i]) with mask[i] != 0; the spans must
  // outlive this. cauchy_scale 0: plain least squares.
  RobustCorrespondences(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                        double cauchy_scale)
      : x_ref_(x_ref), x_cur_(x_cur), mask_(mask), c2_(cauchy_scale * cauchy_scale) {}

  // Calls f(x_ref, x_cur) for every pair the mask keeps, in index order (the
  // order the sums are made in, so the bits do not depend on the caller).
  template <typename F>
  void for_each(F&& f) const {
    for (std::size_t i = 0; i < x_ref_.size(); ++i) {
      if (mask_[i] != 0) f(x_ref_[i], x_cur_[i]);
    }
  }

  // rho(r2) = c^2 log(1 + r2 / c^2).
  double loss(double r2) const { return c2_ > 0 ? c2_ * det_log1p(r2 / c2_) : r2; }
  // rho'(r2): iteratively reweighted least squares puts it on r's Gauss-Newton terms.
  double weight(double r2) const { return c2_ > 0 ? 1.0 / (1.0 + r2 / c2_) : 1.0; }

 private:
  std::span<const Vec3> x_ref_;
  std::span<const Vec3> x_cur_;
  std::span<const std::uint8_t> mask_;
  double c2_;
};

}  // namespace uno
