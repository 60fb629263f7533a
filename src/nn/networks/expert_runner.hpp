// LearnedExpertRunner: a pair of feature maps -> their correlation volume
// (once per pair) -> learned expert k -> the candidate {R, t_norm, log s}.
// The volume stays in the pair network's arena, so the gate (gate_runner.hpp)
// reads the same one. configure() builds every expert; correlate() and
// run() allocate nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "nn/networks/network_runner.hpp"
#include "nn/networks/pose_expert.hpp"

namespace uno::nn {

struct LearnedPose {
  std::array<double, 3> rotation_rad{};      // axis-angle, rad (the convention: networks/README.md)
  std::array<double, 3> translation_unit{};  // |t| = 1, or all zero when the expert gave a zero vector
  double log_scale = 0.0;
};

class LearnedExpertRunner {
 public:
  // pair: the pair network's values; experts: one per learned expert (1 .. N);
  // features: the encoder's feature map (shape and quantisation both networks must accept).
  Status configure(const NetworkValues& pair, std::span<const NetworkValues* const> experts,
                   const TensorDesc& features);
  // Copies both feature maps in and computes the pair's correlation volume.
  Status correlate(std::span<const std::int8_t> features_i, std::span<const std::int8_t> features_j);
  // Expert k in 1 .. expert_count() on the last correlated pair.
  Status run(std::int32_t k, LearnedPose& pose);

  std::int32_t expert_count() const { return expert_count_; }
  std::span<const std::int8_t> volume() const { return pair_.output(0); }
  const TensorDesc& volume_desc() const { return pair_.output_desc(0); }

 private:
  NetworkRunner pair_;
  std::array<NetworkRunner, networks::kMaxLearnedExperts> experts_;
  std::int32_t expert_count_ = 0;
};

// The 7 dequantised outputs -> a LearnedPose (translation normalised).
LearnedPose decode_pose(std::span<const std::int8_t> out, const QuantParams& quant);

}  // namespace uno::nn
