// Post-training quantisation's calibration: the range of every tensor of
// every network over the calibration frames, recorded while the trainer's
// own forward pass runs on them (SpecModule observers), and the int8
// quantisation a range implies.
//
// Two statistics per tensor. kMinMax is the extreme over all calibration
// values: nothing the calibration saw is clipped. kPercentile averages,
// over the calibration calls, each call's 0.01 % and 99.99 % quantiles: a
// few outliers (a saturated pixel, one pair of identical frames in the
// correlation volume) no longer set a step that all other values pay
// for, at the price of clipping them. export_model.hpp says which one the
// exporter uses and why.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "nn/networks/network_spec.hpp"
#include "nn/tensor.hpp"

namespace uno::train {

enum class RangeStatistic { kMinMax, kPercentile };

inline constexpr double kRangePercentile = 99.99;  // and 100 - it at the low end

struct TensorRange {
  double min = 0.0;
  double max = 0.0;
};

class ActivationRecorder {
 public:
  // Every tensor of one forward call of `spec`'s network ([B, C, H, W] each).
  void observe(const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& values);

  bool has(const std::string& network) const { return stats_.count(network) != 0; }
  // The range of tensor t of the network (it must have been observed).
  TensorRange range(const std::string& network, std::int32_t tensor, RangeStatistic statistic) const;

 private:
  struct Stats {
    double min = 0.0, max = 0.0;           // over every value seen
    double low_sum = 0.0, high_sum = 0.0;  // per-call quantiles, summed
    std::int64_t calls = 0;
  };
  std::map<std::string, std::vector<Stats>> stats_;
};

// Asymmetric int8 of a range widened to hold 0 (zero padding and ReLU's
// floor must be exact): scale (max - min) / 255, the zero point rounded.
nn::QuantParams activation_quant(TensorRange range);

}  // namespace uno::train
