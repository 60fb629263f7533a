// How far the int8 model is from the float one it was exported from: the
// runtime's int8 engine (src/nn, the model as loaded from its file) against
// the trainer's float forward pass (torch, the checkpoint's weights) on
// held frames.
//
// - Per layer: each network on the inputs the float pipeline gave it, every
//   layer's output against the float one: relative RMS error (RMS of the
//   difference over RMS of the float values) and the largest difference in
//   steps of the tensor's quantisation.
// - Per output, end to end through the runtime's own runners: the pose of
//   every learned expert from int8 encoder -> pair -> expert (rotation
//   error in degrees; translation error, exp(log s) t / |t|, in percent of
//   the float translation's length), and the depth prior's depth
//   (1 / disparity, as trained) relative error.
#pragma once

#include <cstdint>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <torch/torch.h>

#include "nn/networks/model_bundle.hpp"
#include "nn/status.hpp"
#include "train/spec_module.hpp"
#include "train/trainer.hpp"

namespace uno::train {

struct ErrorStats {
  double sum = 0.0, max = 0.0;
  std::int64_t count = 0;
  std::vector<double> values;  // for the 95th percentile

  void add(double v);
  double mean() const { return count > 0 ? sum / static_cast<double>(count) : 0.0; }
  double p95() const;
};

struct LayerError {
  double diff_squares = 0.0, ref_squares = 0.0;
  double max_steps = 0.0;
  std::int64_t values = 0;
  double relative_rms() const;
};

// Per network, per layer (in spec order), from observed forward calls.
class LayerErrorMeter {
 public:
  explicit LayerErrorMeter(const nn::ModelBundle& model) : model_(model) {}
  // Every tensor of one float forward call of `spec`'s network; at most
  // `max_items` of its batch are run in int8.
  nn::Status add(const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& call, std::int64_t max_items);
  void print(std::FILE* out) const;

 private:
  const nn::ModelBundle& model_;
  std::map<std::string, std::vector<LayerError>> errors_;
  std::vector<std::string> order_;
};

struct OutputErrors {
  std::map<std::string, ErrorStats> rotation_deg;     // per expert
  std::map<std::string, ErrorStats> translation_pct;  // per expert
  ErrorStats depth_relative;
  void print(std::FILE* out) const;
};

// The modules of the float side by network name ("encoder", "expert1", ...).
using FloatModules = std::map<std::string, SpecModuleImpl*>;

// End to end on the batch's triplets: (t-1, t) and (t, t+1) through every
// learned expert, and the depth of all three frames.
nn::Status measure_outputs(const nn::ModelBundle& model, FloatModules& modules, const TripletBatch& batch,
                           OutputErrors& errors);

}  // namespace uno::train
