// SpecModule: the differentiable float forward pass of a network
// definition (nn::NetworkSpec, src/nn/networks), with its weights as torch
// parameters named after the spec's layers. The runtime builds its int8
// graph from the same layer list, so the two cannot drift apart;
// tests/train checks the forward pass against the engine's float reference
// (nn::FloatRunner) on the same weights, layer kind by layer kind.
//
// Layout: tensors are NCHW ([B, C, H, W]; a vector is [B, C, 1, 1]); the
// engine's NHWC order matters only where a map is flattened (linear, GRU
// input), which follows the engine's h, w, c order.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <torch/torch.h>

#include "nn/graph.hpp"
#include "nn/networks/network_spec.hpp"

namespace uno::train {

class SpecModuleImpl : public torch::nn::Module {
 public:
  // Parameters start at PyTorch's default initialisation (Kaiming-uniform
  // for conv and linear, uniform(+-1/sqrt(units)) for the GRU), drawn from
  // torch's global generator.
  explicit SpecModuleImpl(const nn::NetworkSpec& spec);

  // Every tensor of the network, inputs first, in the spec's numbering.
  // inputs: one per spec input, [B, C, H, W] with the input's channels (a
  // GRU state [B, units, 1, 1]). H and W may differ from the spec's: the
  // parameters do not depend on them (the networks are convolutional up to
  // a grid pool), so one module trains on frames of any size the layers
  // accept, as one model file runs on any camera (build_graph.hpp's rebuild).
  std::vector<torch::Tensor> forward_all(const std::vector<torch::Tensor>& inputs);
  // The graph's outputs only.
  std::vector<torch::Tensor> forward(const std::vector<torch::Tensor>& inputs);

  // Replaces every parameter with the int8 weights of a graph built from
  // this spec, dequantised as the float reference does (bias at input
  // scale * weight scale).
  void load_dequantised(const nn::Graph& graph);

  const nn::NetworkSpec& spec() const { return spec_; }

  // Called by every forward_all() with all the tensors of that call (the
  // exporter's calibration, calibration.hpp); an empty function: none.
  using Observer = std::function<void(const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& values)>;
  void set_observer(Observer observer) { observer_ = std::move(observer); }

  // The parameters of layer i: {weight, bias or undefined} (GRU:
  // {w_ih, w_hh, b_ih or undefined, b_hh or undefined}). Weight layouts
  // are torch's (conv [O, I, k, k], depthwise [C, 1, k, k], linear [O, I]).
  const std::vector<torch::Tensor>& layer_parameters(std::size_t i) const { return params_[i]; }

 private:
  torch::Tensor run_layer(std::size_t index, const std::vector<torch::Tensor>& values) const;
  void register_layer(std::size_t index);

  nn::NetworkSpec spec_;
  std::vector<std::vector<torch::Tensor>> params_;
  Observer observer_;
};
TORCH_MODULE(SpecModule);

// Int8 weights of `rows` rows dequantised (data * per-row scale), as a
// [rows, per_row] float tensor in the engine's layout.
torch::Tensor dequantised_rows(const nn::Weights& w, std::int64_t rows, std::int64_t per_row);

// The local correlation of the engine (src/nn/README.md): channel
// (dy + d)(2d + 1) + (dx + d) holds the channel mean of a(y, x) b(y + dy, x + dx),
// b zero outside the map.
torch::Tensor local_correlation(const torch::Tensor& a, const torch::Tensor& b, std::int32_t max_displacement);

}  // namespace uno::train
