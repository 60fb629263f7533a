// A small fixed-size Levenberg-Marquardt loop (after Ceres' tiny_solver):
// the problem supplies the normal equations at a state and a retraction
// onto its manifold; everything lives on the stack.
//
// Problem interface:
//   using State = ...;
//   static constexpr int kDim;                       // tangent-space dimension
//   double linearize(const State&, Eigen::Matrix<double, kDim, kDim>& JtJ,
//                    Eigen::Matrix<double, kDim, 1>& Jtr) const;  // returns 0.5 |r|^2
//   double cost(const State&) const;                 // 0.5 |r|^2
//   State retract(const State&, const Eigen::Matrix<double, kDim, 1>& delta) const;
#pragma once

#include <cmath>

#include <Eigen/Core>

namespace uno {

struct LmOptions {
  int max_iterations = 10;
  double initial_lambda = 1e-4;
  double max_lambda = 1e8;
  double lambda_factor = 10.0;
  double min_relative_decrease = 1e-10;  // stop once a step gains less than this fraction
};

struct LmSummary {
  double initial_cost = 0;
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
  double lambda = options.initial_lambda;
  for (int it = 0; it < options.max_iterations && lambda <= options.max_lambda; ++it) {
    ++summary.iterations;
    MatD A = JtJ;
    // Marquardt's scaling of the damping by the diagonal keeps the step
    // invariant to the parameters' units (rotation rad vs unit-sphere moves).
    for (int k = 0; k < kDim; ++k) A(k, k) += lambda * (JtJ(k, k) + 1e-12);
    const VecD delta = A.ldlt().solve(-Jtr);
    if (!delta.allFinite()) break;
    const typename Problem::State candidate = problem.retract(state, delta);
    const double candidate_cost = problem.cost(candidate);
    if (!(candidate_cost < cost)) {
      lambda *= options.lambda_factor;
      continue;
    }
    const double decrease = (cost - candidate_cost) / std::max(cost, 1e-300);
    state = candidate;
    ++summary.accepted_steps;
    lambda /= options.lambda_factor;
    cost = problem.linearize(state, JtJ, Jtr);
    if (decrease < options.min_relative_decrease) break;
  }
  summary.final_cost = cost;
  return summary;
}

}  // namespace uno
