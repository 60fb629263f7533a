// The small fixed-size Levenberg-Marquardt / Gauss-Newton loop of uno, in
// the shape of Ceres' tiny_solver: sizes fixed at compile time by the
// problem, everything on the stack, a typed status. The problem supplies the
// normal equations at a state and a retraction onto its manifold. With
// initial_lambda = 0 it is plain Gauss-Newton that stops at the first step
// that does not lower the cost (the damping has nothing to grow from).
//
// Problem interface:
//   using State = ...;
//   static constexpr int kDim;                       // tangent-space dimension
//   double linearize(const State&, Eigen::Matrix<double, kDim, kDim>& JtJ,
//                    Eigen::Matrix<double, kDim, 1>& Jtr) const;  // returns the cost
//   double cost(const State&) const;                 // c |r|^2, the same c > 0 as linearize
//   State retract(const State&, const Eigen::Matrix<double, kDim, 1>& delta) const;
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>

namespace uno {

struct LmOptions {
  int max_iterations = 10;  // linear solves, accepted or not
  double initial_lambda = 1e-4;
  double max_lambda = 1e8;
  double lambda_factor = 10.0;
  double min_relative_decrease = 1e-10;  // stop once a step gains less than this fraction
};

enum class LmStatus {
  kConverged,      // an accepted step gained less than min_relative_decrease
  kMaxIterations,  // max_iterations linear solves
  kNoDescent,      // no step lowers the cost: lambda passed max_lambda (or Gauss-Newton's step failed)
  kNonFiniteStep,  // the damped normal equations gave a non-finite step (singular or NaN)
};

struct LmSummary {
  LmStatus status = LmStatus::kMaxIterations;
  double initial_cost = 0;
  // The cost at the final state: linearize's, or cost()'s when the last step
  // was accepted (the final state is not linearised only to report it).
  double final_cost = 0;
  int iterations = 0;
  int accepted_steps = 0;
};

template <typename Problem>
LmSummary minimize_lm(const Problem& problem, typename Problem::State& state, const LmOptions& options) {
  constexpr int kDim = Problem::kDim;
  using MatD = Eigen::Matrix<double, kDim, kDim>;
  using VecD = Eigen::Matrix<double, kDim, 1>;
  MatD JtJ;
  VecD Jtr;
  LmSummary summary;
  double cost = problem.linearize(state, JtJ, Jtr);
  summary.initial_cost = cost;
  bool linearized = true;  // JtJ, Jtr and cost are linearize's at state
  double lambda = options.initial_lambda;
  for (int it = 0; it < options.max_iterations; ++it) {
    if (!(lambda <= options.max_lambda)) {
      summary.status = LmStatus::kNoDescent;
      break;
    }
    if (!linearized) {
      cost = problem.linearize(state, JtJ, Jtr);
      linearized = true;
    }
    ++summary.iterations;
    MatD A = JtJ;
    // Marquardt's scaling of the damping by the diagonal keeps the step
    // invariant to the parameters' units (rotation rad vs unit-sphere moves).
    for (int k = 0; k < kDim; ++k) A(k, k) += lambda * (JtJ(k, k) + 1e-12);
    const VecD delta = A.ldlt().solve(-Jtr);
    if (!delta.allFinite()) {
      summary.status = LmStatus::kNonFiniteStep;
      break;
    }
    const typename Problem::State candidate = problem.retract(state, delta);
    const double candidate_cost = problem.cost(candidate);
    if (!(candidate_cost < cost)) {
      lambda *= options.lambda_factor;
      if (lambda == 0.0) {
        summary.status = LmStatus::kNoDescent;
        break;
      }
      continue;
    }
    const double decrease = (cost - candidate_cost) / std::max(cost, 1e-300);
    state = candidate;
    ++summary.accepted_steps;
    lambda /= options.lambda_factor;
    cost = candidate_cost;
    linearized = false;
    if (decrease < options.min_relative_decrease) {
      summary.status = LmStatus::kConverged;
      break;
    }
  }
  summary.final_cost = cost;
  return summary;
}

}  // namespace uno
