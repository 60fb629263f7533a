#include "train/calibration.hpp"

#include <algorithm>
#include <cmath>

namespace uno::train {
namespace {

// Quantiles on at most this many values of a call (an even stride through
// the tensor): torch's kthvalue on the whole depth map would be slow.
constexpr std::int64_t kQuantileSamples = 1 << 18;
// A range narrower than this is widened to it (a constant tensor still
// needs a positive scale).
constexpr double kMinRange = 1e-6;

double value_at_percent(const torch::Tensor& flat, double percent) {
  const std::int64_t n = flat.numel();
  const auto k = std::clamp<std::int64_t>(static_cast<std::int64_t>(std::llround(percent / 100.0 * (n - 1))) + 1, 1, n);
  return std::get<0>(flat.kthvalue(k)).item<double>();
}

}  // namespace

void ActivationRecorder::observe(const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& values) {
  torch::NoGradGuard no_grad;
  auto& stats = stats_[spec.name];
  stats.resize(values.size());
  for (std::size_t t = 0; t < values.size(); ++t) {
    const auto all = values[t].detach().reshape({-1}).to(torch::kFloat32);
    const std::int64_t stride = std::max<std::int64_t>(1, all.numel() / kQuantileSamples);
    const auto flat = all.index({torch::indexing::Slice(0, torch::indexing::None, stride)}).contiguous();
    Stats& s = stats[t];
    const double lo = all.min().item<double>();
    const double hi = all.max().item<double>();
    s.min = s.calls == 0 ? lo : std::min(s.min, lo);
    s.max = s.calls == 0 ? hi : std::max(s.max, hi);
    s.low_sum += value_at_percent(flat, 100.0 - kRangePercentile);
    s.high_sum += value_at_percent(flat, kRangePercentile);
    ++s.calls;
  }
}

TensorRange ActivationRecorder::range(const std::string& network, std::int32_t tensor, RangeStatistic statistic) const {
  const Stats& s = stats_.at(network).at(static_cast<std::size_t>(tensor));
  if (statistic == RangeStatistic::kMinMax) return {s.min, s.max};
  const double n = static_cast<double>(s.calls);
  return {s.low_sum / n, s.high_sum / n};
}

nn::QuantParams activation_quant(TensorRange range) {
  double lo = std::min(range.min, 0.0);
  double hi = std::max(range.max, 0.0);
  if (hi - lo < kMinRange) hi = lo + kMinRange;
  const double scale = (hi - lo) / 255.0;
  const double zero_point = std::clamp(std::round(-128.0 - lo / scale), -128.0, 127.0);
  return {static_cast<float>(scale), static_cast<std::int32_t>(zero_point)};
}

}  // namespace uno::train
