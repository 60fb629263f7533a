#include "geometry/model_selection.hpp"

#include <algorithm>
#include <cmath>

#include "core/det_math.hpp"
#include "core/median.hpp"

namespace uno {
namespace {

constexpr double kDataDim = 4.0;  // r: (x_ref, y_ref, x_cur, y_cur)
constexpr double kLambda3 = 2.0;
constexpr double kChi2Median[] = {0.0, 0.4549, 1.3863};  // by degrees of freedom

}  // namespace

double robust_sigma(std::span<const double> err2, std::span<const std::uint8_t> use, int codim,
                    std::span<double> scratch) {
  int count = 0;
  for (std::size_t i = 0; i < use.size(); ++i) {
    if (use[i] != 0) scratch[count++] = err2[i];
  }
  if (count == 0 || codim < 1 || codim > 2) return 0;
  const double median_err2 = upper_median_in_place(scratch.first(static_cast<std::size_t>(count)));
  return std::sqrt(median_err2 / kChi2Median[codim]);
}

GricScore compute_gric(const GricModel& model, std::span<const double> err2, std::span<const std::uint8_t> use,
                       double sigma) {
  const double inv_sigma2 = 1.0 / (sigma * sigma);
  const double cap = kLambda3 * (kDataDim - model.manifold_dim);
  GricScore out;
  for (std::size_t i = 0; i < use.size(); ++i) {
    if (use[i] == 0) continue;
    out.score += std::min(err2[i] * inv_sigma2, cap);
    ++out.points;
  }
  const double n = out.points;
  const double lambda1 = det_log(kDataDim);
  const double lambda2 = det_log(kDataDim * std::max(n, 1.0));
  out.score += lambda1 * model.manifold_dim * n + lambda2 * model.params;
  return out;
}

}  // namespace uno
