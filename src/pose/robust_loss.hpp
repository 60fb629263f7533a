// Huber loss on a squared residual norm s = |r|^2 (Ceres convention):
//   rho(s) = s                         for s <= delta^2
//          = 2 delta sqrt(s) - delta^2 otherwise.
// Quadratic near zero (efficient for Gaussian noise), linear in |r| beyond
// delta so that one gross outlier pulls with bounded force.
#pragma once

#include <cmath>

namespace uno {

class HuberLoss {
 public:
  explicit HuberLoss(double delta) : delta_(delta), delta2_(delta * delta) {}

  double cost(double s) const { return s <= delta2_ ? s : 2.0 * delta_ * std::sqrt(s) - delta2_; }

  // rho'(s): the IRLS weight of the residual in the Gauss-Newton normal equations.
  double weight(double s) const { return s <= delta2_ ? 1.0 : delta_ / std::sqrt(s); }

  double delta() const { return delta_; }

 private:
  double delta_;
  double delta2_;
};

}  // namespace uno
