// Absolute trajectory error: positions after aligning the whole estimate.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "uno/tools/eval.hpp"

namespace uno {
namespace {

constexpr std::size_t kMinAtePairs = 3;

double median_of(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  return n % 2 == 1 ? values[n / 2] : 0.5 * (values[n / 2 - 1] + values[n / 2]);
}

}  // namespace

Result<AteStats> compute_ate(const PosePairs& pairs, bool with_scale) {
  if (pairs.est.size() != pairs.gt.size()) return input_error("ATE: estimate and ground truth counts differ");
  if (pairs.size() < kMinAtePairs) {
    return input_error("ATE needs at least 3 matched poses, got " + std::to_string(pairs.size()));
  }
  std::vector<Vec3> p_est, p_gt;
  p_est.reserve(pairs.size());
  p_gt.reserve(pairs.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    p_est.push_back(pairs.est[i].translation());
    p_gt.push_back(pairs.gt[i].translation());
  }
  Result<Sim3> alignment = umeyama_alignment(p_est, p_gt, with_scale);
  if (!alignment.ok()) return alignment.error();

  AteStats stats;
  stats.pairs = pairs.size();
  stats.alignment = *alignment;
  std::vector<double> errors_m(pairs.size());
  double sum_sq = 0.0, sum = 0.0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    errors_m[i] = (p_gt[i] - stats.alignment.apply(p_est[i])).norm();
    sum_sq += errors_m[i] * errors_m[i];
    sum += errors_m[i];
    stats.max_m = std::max(stats.max_m, errors_m[i]);
  }
  const auto n = static_cast<double>(pairs.size());
  stats.rmse_m = std::sqrt(sum_sq / n);
  stats.mean_m = sum / n;
  stats.median_m = median_of(std::move(errors_m));
  return stats;
}

std::string ate_summary_line(const AteStats& ate, bool with_scale) {
  char line[160];
  std::snprintf(line, sizeof line, "ATE %.6f m rmse (%s, scale %.4f, %zu poses)", ate.rmse_m,
                with_scale ? "Sim3" : "SE3", ate.alignment.scale, ate.pairs);
  return line;
}

}  // namespace uno
