// Model: a graph loaded from a model file, with the weights it owns. The
// file format is described in src/nn/README.md. Loading checks everything
// (envelope, checksum, every record, every shape against what the layers
// imply) and reports the first problem as a typed Status naming it and the
// byte offset or layer; it never reads outside the buffer.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nn/graph.hpp"
#include "nn/status.hpp"

namespace uno::nn {

class Model {
 public:
  Model() = default;
  Model(const Model&) = delete;  // the graph points into this model's buffers
  Model& operator=(const Model&) = delete;
  Model(Model&&) = default;  // vectors move their buffers: the pointers stay valid
  Model& operator=(Model&&) = default;

  const Graph& graph() const { return graph_; }

 private:
  friend class ModelLoader;
  Graph graph_;
  std::vector<std::int8_t> weights_;
  std::vector<float> scales_;
  std::vector<std::int32_t> biases_;
};

// Replaces `model` with the one in `bytes` (the bytes may be freed after).
Status load_model(std::span<const std::uint8_t> bytes, Model& model);

// The file of a graph: its shapes, parameters, quantisation and the weights
// it borrows, for the training tool and tests.
std::vector<std::uint8_t> write_model(const Graph& graph);

}  // namespace uno::nn
