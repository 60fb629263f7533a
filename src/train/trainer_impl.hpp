// The torch side of Trainer (trainer.hpp), shared by the trainer and the
// exporter: the modules, Adam and the cameras' pixel rays.
#pragma once

#include <cmath>
#include <map>
#include <memory>

#include <torch/torch.h>

#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/pair_correlation.hpp"
#include "nn/networks/pose_expert.hpp"
#include "train/moe_forward.hpp"
#include "train/self_supervised_loss.hpp"
#include "train/spec_module.hpp"
#include "train/torch_camera.hpp"
#include "train/trainer.hpp"

namespace uno::train {

// Predicted depth = 1 / disparity, disparity = kMin + (kMax - kMin) *
// sigmoid(network output): monodepth2's range (0.1 to 100 scene units). The
// map is affine in the sigmoid, so the runtime's affine fit applies to
// sigmoid(output) directly.
inline constexpr double kMinDisparity = nn::networks::kDepthPriorMinDisparity;
inline constexpr double kMaxDisparity = nn::networks::kDepthPriorMaxDisparity;

// The modules' nominal input sizes: their parameters do not depend on the
// input size (fully convolutional up to the grid pool), so any size the
// specs accept runs on the same weights.
inline constexpr std::int32_t kNominalHeight = 96;
inline constexpr std::int32_t kNominalWidth = 128;

struct Trainer::Impl {
  struct CameraEntry {
    TorchCamera camera;
    CameraPoints rays;
  };

  explicit Impl(const TrainerConfig& c);

  TripletPrediction predict(const TripletBatch& b, MoeOutputs* moe = nullptr);
  LossTerms losses(const TripletBatch& b, MoeStats* stats = nullptr);
  // The pairs' poses: learned expert 1 alone, or the MoE (moe_out filled);
  // direction_norm: the experts' direction_norm_penalty (view_synthesis.hpp).
  RigidTransform pair_poses(const std::vector<torch::Tensor>& encoded, int n, const TripletBatch& b,
                            MoeOutputs* moe_out, torch::Tensor& direction_norm);
  static StepLosses to_step_losses(const LossTerms& t);

  template <typename Fn>
  void for_each_module(Fn fn) {
    fn("depth", *depth);
    fn("encoder", *encoder);
    fn("pair", *pair);
    fn("expert1", *expert);
    if (!config.moe.enabled) return;
    for (std::size_t k = 1; k < moe.experts.size(); ++k) {
      fn(nn::networks::expert_name(static_cast<std::int32_t>(k + 1)), *moe.experts[k]);
    }
    fn("gate", *moe.gate);
    fn("graph", *moe.graph);
  }

  TrainerConfig config;
  SpecModule depth{nullptr};
  SpecModule encoder{nullptr};
  SpecModule pair{nullptr};
  SpecModule expert{nullptr};             // learned expert 1 (also moe.experts[0])
  MoeNetworks moe;                        // experts 1 .. N, gate, graph when config.moe.enabled
  std::vector<torch::Tensor> parameters;  // every module's, in for_each_module order
  std::unique_ptr<torch::optim::Adam> optimizer;
  std::map<int, CameraEntry> cameras;
  std::int64_t steps = 0;
};

}  // namespace uno::train
