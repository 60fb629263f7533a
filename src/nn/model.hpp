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

// One network's body (version 1's payload: inputs, layers, outputs), which
// a version-2 bundle (networks/model_bundle.hpp) holds once per network.
// file_offset: where `body` starts in its file, for the errors' offsets.
Status load_graph_body(std::span<const std::uint8_t> body, std::size_t file_offset, Model& model);
void append_graph_body(const Graph& graph, std::vector<std::uint8_t>& out);

// Checks a file's magic, version (must be expected_version), flags,
// announced length and CRC-32; on success `payload` is what lies between
// the header and the checksum.
Status check_model_envelope(std::span<const std::uint8_t> bytes, std::uint16_t expected_version,
                            std::span<const std::uint8_t>& payload);
// Header (magic, version, flags 0, length) + payload + CRC-32.
std::vector<std::uint8_t> wrap_model_payload(std::uint16_t version, std::span<const std::uint8_t> payload);

}  // namespace uno::nn
