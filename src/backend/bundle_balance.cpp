// The bundle adjuster's balance of the photometric term against the
// reprojection term by their measured noise (photometric_balance_by_residuals).
#include <algorithm>
#include <cmath>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_blocks.hpp"
#include "backend/inverse_depth_reprojection.hpp"
#include "backend/photometric_residual.hpp"

namespace uno {

using bundle::at;

namespace {

// sigma of a normal distribution from the median of |r|.
constexpr double kMadToSigma = 1.4826;

}  // namespace

double BundleAdjuster::reprojection_sigma(const WindowState& state) {
  const BundleProblem& p = *problem_;
  compute_relative_poses(state);
  int n = 0;
  for (int o = 0; o < p.num_observations() && n < static_cast<int>(abs_residuals_.size()); ++o) {
    if (!obs_used_[at(o)]) continue;
    const BundleObservation& ob = p.observation(o);
    const BundleLandmark& lm = p.landmark(ob.landmark);
    Vec2 r;
    if (!inverse_depth_residual(relative_pose(ob.keyframe, lm.host_keyframe), lm.xy_host,
                                state.inv_depth_per_m[at(ob.landmark)], ob.xy, &r))
      continue;
    abs_residuals_[at(n++)] = std::abs(r.x());
    abs_residuals_[at(n++)] = std::abs(r.y());
  }
  if (n == 0) return 0.0;
  std::nth_element(abs_residuals_.begin(), abs_residuals_.begin() + n / 2, abs_residuals_.begin() + n);
  return kMadToSigma * abs_residuals_[at(n / 2)];
}

double BundleAdjuster::photometric_sigma(const WindowState& state) {
  const BundleProblem& p = *problem_;
  compute_relative_poses(state);
  int n = 0;
  for (int q = 0; q < p.num_photometric_points(); ++q) {
    const int h = p.photometric_point(q).host_keyframe;
    const Brightness host{state.brightness_a[at(h)], state.brightness_b[at(h)]};
    for (int t = 0; t < p.num_keyframes(); ++t) {
      if (!pair_used_[at(q * kMaxWindowKeyframes + t)]) continue;
      const Brightness target{state.brightness_a[at(t)], state.brightness_b[at(t)]};
      PatternValues r;
      if (!photometric_residual(relative_pose(t, h), pattern_xy_[at(q)], state.point_inv_depth_per_m[at(q)],
                                host_values_[at(q)], host, target, *p.camera(), level_scale_,
                                p.image(t).level[at(level_)], &r))
        continue;
      for (int i = 0; i < kPatternPixels; ++i) abs_residuals_[at(n++)] = std::abs(r[at(i)]);
    }
  }
  if (n == 0) return 0.0;
  std::nth_element(abs_residuals_.begin(), abs_residuals_.begin() + n / 2, abs_residuals_.begin() + n);
  return kMadToSigma * abs_residuals_[at(n / 2)];
}

// Each term's weight should be its inverse noise variance; the fixed
// balance assumes 1 px against 8 grey levels, but on clean renders the
// corners are good to a tenth of a pixel while the patches' model error
// stays at several grey levels, and there the fixed balance lets the
// images bend poses the corners had right. The robust residual scales at
// level 0's start measure both noises on the window at hand.
double BundleAdjuster::photometric_balance() {
  if (!options_.photometric_balance_by_residuals) return 1.0;
  select_photometric(0, /*reject_outliers=*/true);
  const double sigma_reprojection_norm = reprojection_sigma(state_);
  const double sigma_photometric = photometric_sigma(state_);
  if (!(sigma_reprojection_norm > 0.0) || !(sigma_photometric > 0.0)) return 1.0;  // no corners: nothing to balance
  const double r = sigma_reprojection_norm / options_.photometric_reference_pixel_sigma_norm;
  const double p = options_.photometric_reference_sigma / sigma_photometric;
  return r * r * p * p;
}

}  // namespace uno
