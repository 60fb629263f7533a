// Sliding-window bundle adjustment: Gauss-Newton with Levenberg-Marquardt
// damping over the keyframe poses, the per-keyframe affine depth maps
// (A, B) and the landmarks' inverse depths of a BundleProblem.
//
// Cost (all terms summed, no 1/2):
//   sum_obs   huber(|pi(q) - xy|^2)                    normalised units
//   sum_prior prior_weight * (inv_depth - 1 / (A d^ + B))^2
//   sum_edge  r^T Info r,  r = log(T_j T_i^-1 T_j_i^-1)  (rho, phi)
//   gauge     scale_gauge_weight * (|c_b - c_a| - distance_m)^2
//   prior     2 b^T delta + delta^T H delta   (marginal_prior.hpp)
//   geo       sum_obs geometric_weight * huber(r_geo^2)    (geometric_residual.hpp)
//   photo     photometric_weight * sum_point sum_target sum_pattern huber(r^2)
//             + brightness_prior_weight * sum_k (a_k^2 + b_k^2)
//             intensities in [0, 1] (photometric_residual.hpp)
//
// Photometric term (when the problem has a camera, images and points and
// photometric_weight > 0): each point's inverse depth is eliminated like a
// landmark's; each keyframe with an image gets brightness unknowns (a, b)
// but the first such keyframe, which holds the brightness gauge. It runs
// coarse to fine: an LM loop on each pyramid level from photometric_levels
// - 1 down to 0, each from where the coarser one ended (a wide basin
// first, then the precision of the full image); the other terms are in
// every level's cost. The report's costs are level 0's, the initial one
// at the start state, so that they compare.
//
// Unknowns: per keyframe the left perturbation xi = (rho, phi) of
// T_cam_world (T' = exp(xi) T) unless the pose is fixed, plus (A, B) when it
// has_affine; per landmark its inverse depth, which is eliminated by the
// Schur complement (one 1x1 block per landmark). The reduced camera system
// (<= 10 unknowns per keyframe, <= kMaxReducedDof) is solved densely by
// Cholesky.
//
// Gauge (a monocular window has 7 free dof: pose and scale):
//   - pose: keyframe 0 (the oldest) is always held fixed, whatever its
//     pose_fixed flag; pose_fixed can fix further keyframes.
//   - scale: the problem's ScaleGauge softly holds the distance between the
//     centres of keyframes a and b (default 0 and 1) at distance_m, by the
//     quadratic term above. distance_m <= 0 means "keep the distance the
//     poses have when the solve starts" (scale-neutral); a metric source
//     (the front-end's metric initialisation, an odometer) can set it. The
//     weight is moderate on purpose: scale is a pure gauge freedom, so any
//     weight pins it, while a stiff penalty on the curved |c_b - c_a| = d
//     surface slows Gauss-Newton down (measured: weight 1e6 took 16
//     iterations from the truth, 1e2 takes 5-6 from a 5 cm / 2 deg start).
//     The term is skipped when both poses are fixed (the scale is fixed
//     already) or the window has fewer than two keyframes, and is switched
//     off by ScaleGauge::keyframe_a = -1 when relative-pose edges with
//     metric translation fix the scale.
//   (A, B) bring no gauge of their own once the scale is fixed.
//
// configure-free: all scratch lives in the object (fixed capacities, about
// 0.35 MB: create it once, statically or at start-up, not on a small
// stack), so solve() never touches the heap. Deterministic: same input ->
// same bits (fixed evaluation order, no threads).
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "backend/bundle_problem.hpp"
#include "backend/geometric_residual.hpp"
#include "backend/photometric_pattern.hpp"
#include "backend/window_capacity.hpp"

namespace uno {

struct BundleAdjusterOptions {
  int max_iterations = 10;  // linear solves (accepted or rejected LM steps)
  // Huber threshold on |r| (normalised units); 0.004 is 2 px at f = 500 px.
  double huber_delta_norm = 0.004;
  double initial_lambda = 1e-4;  // Marquardt damping, relative to the diagonal
  // Converged when an accepted step lowers the cost by less than this share...
  double function_tolerance = 1e-8;
  // ... or the largest step component is below this ...
  double step_tolerance = 1e-10;
  // ... or the largest gradient component is below this.
  double gradient_tolerance = 1e-14;
  // 1 / m^2; see "Gauge" above for why it is not large.
  double scale_gauge_weight = 1e2;
  // Photometric term (see above); 0: off.
  double photometric_weight = 0.0;
  double photometric_huber_delta = 8.0 / 255.0;    // intensity units
  int photometric_levels = kMaxPhotometricLevels;  // 1 .. kMaxPhotometricLevels
  int photometric_coarse_iterations = 3;           // LM iterations on each level above 0
  // A point's pairs reach at most this many keyframes from its host: the
  // patch (one inverse depth for its 8 pixels: fronto-parallel) deforms
  // with the baseline, and the cost grows with the pairs. 1 helps the
  // forward-moving car render and loses elsewhere
  // (bench/experiments/2026-12-24-photometric-geometric.md).
  int photometric_max_keyframe_gap = 3;
  // Rescale photometric_weight per solve by the measured noise of the two
  // terms, (sigma_reprojection / reference_pixel_sigma)^2 *
  // (reference_sigma / sigma_photometric)^2, robust sigmas (1.4826 median
  // |r|) at level 0's start; photometric_weight was balanced for the
  // reference sigmas. Without corners (terms = photometric): no rescaling.
  bool photometric_balance_by_residuals = true;
  double photometric_reference_pixel_sigma_norm = 0.002;  // 1 px at f = 500 px
  double photometric_reference_sigma = 8.0 / 255.0;
  // Pattern rms (intensity) beyond which a pair is an outlier at a level's start.
  double photometric_outlier_rms = 24.0 / 255.0;
  // Inverse-depth search: candidates seed * 2^(i / 2), |i| <= this.
  int photometric_depth_search_steps = 4;
  // Holds brightness unknowns that few pixels see; per unit of a or b.
  double brightness_prior_weight = 1e-3;
  // Geometric term (each observation's geometric_weight; 0 everywhere: off):
  // Huber threshold on the normalised depth difference (0.05: the two
  // depths differ by about 10 %).
  double geometric_huber_delta = 0.05;
};

// The report's costs by term (the sum is final_cost), at the final state.
struct BundleTermCosts {
  double reprojection = 0.0;
  double depth_prior = 0.0;
  double photometric = 0.0;  // with the brightness prior
  double geometric = 0.0;
  double other = 0.0;        // edges, scale gauge, marginal prior
};

struct BundleReport {
  bool ok = false;  // false: invalid problem (reason says why); problem untouched
  const char* reason = "";
  int iterations = 0;      // linear solves
  int accepted_steps = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  bool converged = false;  // a tolerance fired (not just the iteration cap)
  int valid_observations = 0;    // in front of both cameras at the start (used)
  int inlier_observations = 0;   // of those, |r| <= huber_delta_norm at the end
  int photometric_points = 0;    // points with a residual at level 0
  int photometric_residuals = 0;  // their (point, target) pairs at level 0
  double photometric_balance = 1.0;  // the factor photometric_balance_by_residuals applied
  BundleTermCosts final_terms;
};

class BundleAdjuster {
 public:
  explicit BundleAdjuster(const BundleAdjusterOptions& options = {}) : options_(options) {}

  // Refines problem's poses, affine parameters and inverse depths in place.
  BundleReport solve(BundleProblem& problem);

  const BundleAdjusterOptions& options() const { return options_; }
  void set_options(const BundleAdjusterOptions& options) { options_ = options; }

  // Total cost of the problem as it stands (same terms and validity rules
  // as solve; observations behind a camera are left out). For tests.
  double cost(const BundleProblem& problem);

  // Marginalises keyframe 0 out of the problem as it stands: the Gauss-Newton
  // system of all its terms at the current estimate (every pose free, no
  // scale gauge, landmarks eliminated), then the Schur complement of
  // keyframe 0's pose. *out gets one block per other keyframe (keyframe
  // k -> block k - 1, linearised at its current pose; frame_index left to
  // the caller). The problem should hold only the terms that leave with
  // keyframe 0: the landmarks it hosts and the prior it carries. No pose
  // may be pose_fixed and no keyframe has_affine (affine maps are not
  // marginalised). False (and *out emptied) otherwise, or when keyframe 0
  // is not constrained by those terms. No heap use (fixed-size blocks).
  bool marginalize_first_keyframe(const BundleProblem& problem, MarginalPrior* out);

 private:
  using ReducedMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxReducedDof, kMaxReducedDof>;
  using ReducedVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxReducedDof, 1>;

  struct WindowState {
    std::array<SE3, kMaxWindowKeyframes> T_cam_world{};
    std::array<double, kMaxWindowKeyframes> affine_scale{};
    std::array<double, kMaxWindowKeyframes> affine_shift_m{};
    std::array<double, kMaxWindowLandmarks> inv_depth_per_m{};
    std::array<double, kMaxWindowKeyframes> brightness_a{};
    std::array<double, kMaxWindowKeyframes> brightness_b{};
    std::array<double, kMaxPhotometricPoints> point_inv_depth_per_m{};
  };

  // The coupling of one landmark's inverse depth with the reduced unknowns.
  struct LandmarkBlock {
    double H_ll = 0.0;
    double g_l = 0.0;
    std::array<double, kMaxReducedDof> W{};  // d^2 cost / d inv_depth d x_reduced (dense)
    std::array<bool, kMaxWindowKeyframes> touches_pose{};
    std::array<bool, kMaxWindowKeyframes> touches_affine{};
    std::array<bool, kMaxWindowKeyframes> touches_brightness{};
  };

  const char* prepare(const BundleProblem& problem, bool free_first_pose = false);
  void group_observations();         // observations by landmark (counting sort)
  void select_residuals();           // obs_used_, prior_used_ at the start
  const char* choose_scale_gauge();  // gauge_a_, gauge_b_, gauge_distance_m_
  // delta and J_l^-1(delta) of each prior block at state.
  void prior_deltas(const WindowState& state);
  void load_state(const BundleProblem& problem, WindowState* state) const;
  // +inf when a used residual becomes invalid (point behind a camera,
  // negative inverse depth, non-positive prior depth A d^ + B).
  double evaluate_cost(const WindowState& state);
  // T_target_host for every keyframe pair at state (compositions once per pass, not per observation).
  void compute_relative_poses(const WindowState& state);
  const SE3& relative_pose(int target, int host) const {
    return T_target_host_[static_cast<std::size_t>(target * kMaxWindowKeyframes + host)];
  }
  // Linearises landmark l at state (relative poses computed) into block and
  // adds its camera-camera blocks to H_cc_ / g_c_.
  void linearize_landmark(int l, const WindowState& state, LandmarkBlock* block);
  void add_camera_blocks(const Eigen::Matrix<double, 2, 6>& J_host, const Eigen::Matrix<double, 2, 6>& J_target,
                         const Vec2& residual, double w, int ph, int pt);
  void add_depth_prior(int l, const WindowState& state, LandmarkBlock* block);
  // Linearises landmark l and adds W W^T / H_ll (damped) to schur_.
  void add_landmark(int l, const WindowState& state, double lambda);
  void eliminate_landmark(const LandmarkBlock& block, double H_ll);
  void add_edges(const WindowState& state);
  void add_scale_gauge(const WindowState& state);
  void add_marginal_prior(const WindowState& state);
  void build_system(const WindowState& state, double lambda);
  void compute_trial(const WindowState& state);
  double predicted_reduction() const;
  int count_inliers(const WindowState& state);
  double max_gradient() const;
  double max_step() const;
  // The LM loop from state_ at cost; returns the final cost.
  double iterate(double cost, BundleReport* report);
  void write_back(BundleProblem& problem) const;

  // Geometric term (bundle_geometric.cpp): the residuals valid at the start.
  GeometricSamples geometric_samples(int o) const;
  void select_geometric();
  double geometric_cost(const WindowState& state) const;
  void add_geometric(const WindowState& state);

  // Photometric term (bundle_photometric.cpp).
  bool photometric_active() const { return photometric_on_; }
  // Keyframe k's brightness offset (after its pose and affine ones), in prepare().
  void layout_brightness(int k);
  // The (point, target) pairs valid at the start of a level and the hosts'
  // pattern intensities on it.
  // reject_outliers: pairs whose pattern already disagrees by more than
  // photometric_outlier_rms stay out (occlusions, a wrong depth).
  void select_photometric(int level, bool reject_outliers);
  // The points' inverse depths by a search along each one's epipolar lines
  // (poses held) around the start value, on the current level's pairs.
  void search_point_depths();
  // Mean Huber cost per pair of point q at inverse depth d on the current
  // level, +inf when no pair is readable.
  double point_cost(int q, double inv_depth_per_m) const;
  double photometric_cost(const WindowState& state) const;
  void add_photometric_point(int p, const WindowState& state, double lambda);
  void add_brightness_prior(const WindowState& state);
  // Coarse to fine; returns level 0's final cost.
  double solve_photometric_levels(BundleReport* report);
  // Back-substitution of the points' inverse depths (dx_p_) from dx_c_.
  void photometric_back_substitute();
  double photometric_predicted_gain(double* dx_D_dx) const;
  double photometric_max_abs(bool gradient) const;
  // Robust sigmas (1.4826 * median |r|) of the used reprojection residuals
  // (normalised units) and of the current level's photometric residuals.
  double reprojection_sigma(const WindowState& state);
  double photometric_sigma(const WindowState& state);
  // The factor photometric_balance_by_residuals applies (1 when off).
  double photometric_balance();

  BundleAdjusterOptions options_;
  const BundleProblem* problem_ = nullptr;

  // Layout of the reduced system: offsets of each keyframe's pose and
  // affine unknowns, -1 when held fixed.
  std::array<int, kMaxWindowKeyframes> pose_offset_{};
  std::array<int, kMaxWindowKeyframes> affine_offset_{};
  int num_reduced_ = 0;

  // Observations grouped by landmark (counting sort, stable).
  std::array<int, kMaxWindowLandmarks + 1> landmark_obs_begin_{};
  std::array<int, kMaxWindowObservations> obs_by_landmark_{};
  std::array<int, kMaxWindowLandmarks> obs_cursor_{};  // scratch of the sort
  std::array<std::uint8_t, kMaxWindowObservations> obs_used_{};
  std::array<std::uint8_t, kMaxWindowLandmarks> prior_used_{};
  int gauge_a_ = -1, gauge_b_ = -1;  // -1: no scale gauge term
  std::array<Vec6, kMaxPriorBlocks> prior_delta_{};
  std::array<Mat6, kMaxPriorBlocks> prior_J_{};
  MarginalPrior::Vector prior_grad_;  // b + H delta
  double prior_cost_ = 0.0;
  double gauge_distance_m_ = 0.0;

  WindowState state_{};
  WindowState trial_{};
  WindowState start_state_{};  // the photometric solve's start
  std::array<SE3, kMaxWindowKeyframes * kMaxWindowKeyframes> T_target_host_{};
  // Per-landmark couplings of the last build_system, reused by the
  // back-substitution (K * 8 doubles each: ~230 kB in all, traded for not
  // linearising every observation twice per iteration).
  std::array<LandmarkBlock, kMaxWindowLandmarks> landmark_blocks_{};

  ReducedMatrix H_cc_;    // camera-camera Hessian (upper triangle)
  ReducedMatrix schur_;   // sum of W W^T / H_ll (upper triangle)
  ReducedMatrix S_;       // damped Schur complement (full)
  ReducedVector g_c_;     // camera gradient J^T r
  ReducedVector g_red_;   // reduced gradient g_c - sum W g_l / H_ll
  ReducedVector damp_c_;  // lambda * diag of the camera damping
  ReducedVector dx_c_;
  std::array<double, kMaxWindowLandmarks> g_l_{};
  std::array<double, kMaxWindowLandmarks> H_ll_damped_{};
  std::array<double, kMaxWindowLandmarks> damp_l_{};
  std::array<double, kMaxWindowLandmarks> dx_l_{};

  bool geometric_on_ = false;
  std::array<std::uint8_t, kMaxWindowObservations> geometric_used_{};

  // Photometric term: layout, level, valid pairs, host intensities, and the
  // points' Schur blocks as the landmarks'.
  bool photometric_on_ = false;
  int level_ = 0;
  double level_scale_ = 1.0;
  std::array<int, kMaxWindowKeyframes> brightness_offset_{};
  std::array<std::uint8_t, kMaxPhotometricPoints * kMaxWindowKeyframes> pair_used_{};
  std::array<std::array<double, kPatternPixels>, kMaxPhotometricPoints> host_values_{};
  std::array<std::array<Vec2, kPatternPixels>, kMaxPhotometricPoints> pattern_xy_{};  // host bearings on the level
  // Gradient weights of each used pair's pattern, fixed at the level's start
  // (so that the level's cost is one weighted least-squares problem).
  std::array<std::array<double, kPatternPixels>, kMaxPhotometricPoints * kMaxWindowKeyframes> pair_weight_{};
  std::array<LandmarkBlock, kMaxPhotometricPoints> point_blocks_{};
  std::array<double, kMaxPhotometricPoints> g_p_{};
  std::array<double, kMaxPhotometricPoints> H_pp_damped_{};
  std::array<double, kMaxPhotometricPoints> damp_p_{};
  std::array<double, kMaxPhotometricPoints> dx_p_{};
  BundleTermCosts terms_;  // of the last evaluate_cost
  double photometric_scale_ = 1.0;  // multiplies the pair weights of the next select_photometric
  std::array<double, kMaxPhotometricPoints * kMaxWindowKeyframes * kPatternPixels> abs_residuals_{};
  Eigen::LLT<ReducedMatrix> llt_{kMaxReducedDof};
};

}  // namespace uno
