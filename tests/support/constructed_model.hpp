// A whole UNO model with known answers, built from the networks' specs by
// test::ConstantNetwork (every weight 0, the biases chosen): the gate is
// forced to one expert by its logits' bias, learned expert k outputs the
// pose (0, k * kRotationStepRad, 0) rad, translation +z, log s
// kLogScale. Written with the production writer (write_model_bundle), so
// the bytes are exactly a model file. Shared by the bundle, MoE, CLI and
// embedding tests.
#pragma once

#include <memory>
#include <vector>

#include "nn/constant_network.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/model_bundle.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"

namespace uno::nn::test {

inline constexpr QuantParams kConstructedQuant{0.05f, 0};
inline constexpr QuantParams kConstructedFc1Quant{0.001f, 0};  // the pose layer's input
inline constexpr QuantParams kConstructedPoseQuant{0.1f, 0};   // its raw output (pose_expert.hpp's convention)
inline constexpr double kRotationStepRad = 0.01;               // 1.0 raw
inline constexpr double kLogScale = networks::pose_log_scale(0.1);
inline constexpr std::int32_t kConstructedFeatureH = 12;  // the encoder trained at 128 x 96
inline constexpr std::int32_t kConstructedFeatureW = 16;

struct ConstructedModelOptions {
  std::int32_t learned_experts = 3;
  std::int32_t forced_expert = 1;  // the gate's choice; 0 = the geometric expert
  bool with_graph = true;
  std::int32_t graph_keep_bias = 20;  // the graph's keep logit for every pair (> 0 keeps)
};

class ConstructedModel {
 public:
  explicit ConstructedModel(ConstructedModelOptions o = {}) : options_(o) {
    const std::int32_t fh = kConstructedFeatureH;
    const std::int32_t fw = kConstructedFeatureW;
    encoder_ = std::make_unique<ConstantNetwork>(networks::encoder_spec(8 * fh, 8 * fw), kConstructedQuant);
    encoder_->set_input_quant(networks::kEncoderImageInput, kImageInputQuant);
    pair_ = std::make_unique<ConstantNetwork>(networks::pair_correlation_spec(fh, fw), kConstructedQuant);
    gate_ = std::make_unique<ConstantNetwork>(networks::gate_spec(o.learned_experts, fh, fw), kConstructedQuant);
    gate_->set_bias("logits", o.forced_expert, 40);
    graph_ = std::make_unique<ConstantNetwork>(networks::graph_scorer_spec(), kConstructedQuant);
    graph_->set_bias("keep", 0, o.graph_keep_bias);
    for (std::int32_t k = 1; k <= o.learned_experts; ++k) {
      auto& e = experts_.emplace_back(
          std::make_unique<ConstantNetwork>(networks::pose_expert_spec(k, fh, fw), kConstructedQuant));
      e->set_output_quant("fc1", kConstructedFc1Quant);
      e->set_output_quant("pose", kConstructedPoseQuant);
      const std::int32_t bias[] = {0, 1000 * k, 0, 0, 0, 4000, 100};  // x 0.001: raw (0, k, 0), (0, 0, 4), 0.1
      for (std::int32_t i = 0; i < networks::kPoseOutputs; ++i) e->set_bias("pose", i, bias[i]);
    }
  }

  std::vector<BundleNetwork> networks() const {
    std::vector<BundleNetwork> n = {{&encoder_->spec(), &encoder_->values()},
                                    {&pair_->spec(), &pair_->values()},
                                    {&gate_->spec(), &gate_->values()}};
    if (options_.with_graph) n.push_back({&graph_->spec(), &graph_->values()});
    for (const auto& e : experts_) n.push_back({&e->spec(), &e->values()});
    return n;
  }

  std::vector<std::uint8_t> bytes() const {
    std::vector<std::uint8_t> out;
    const auto n = networks();
    (void)write_model_bundle(options_.learned_experts, n, out);
    return out;
  }

 private:
  ConstructedModelOptions options_;
  std::unique_ptr<ConstantNetwork> encoder_, pair_, gate_, graph_;
  std::vector<std::unique_ptr<ConstantNetwork>> experts_;
};

}  // namespace uno::nn::test
