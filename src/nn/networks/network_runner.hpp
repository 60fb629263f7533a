// NetworkRunner: one network of a model, ready to run. configure() (load
// time) builds the engine graph from the network's spec at the camera's
// input size and the model's weights and quantisation, and sizes the arena;
// invoke() allocates nothing. The weights `values` points to are borrowed
// and must outlive the runner (they live in the loaded model).
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "nn/interpreter.hpp"
#include "nn/networks/build_graph.hpp"

namespace uno::nn {

class NetworkRunner {
 public:
  Status configure(const NetworkSpec& spec, const NetworkValues& values);
  Status invoke() { return interpreter_.invoke(); }
  bool configured() const { return graph_ != nullptr; }

  // Graph input i / output i (indices into the spec's input and output lists).
  std::span<std::int8_t> input(std::int32_t i);
  std::span<const std::int8_t> output(std::int32_t i) const;
  const TensorDesc& input_desc(std::int32_t i) const;
  const TensorDesc& output_desc(std::int32_t i) const;
  const Graph& graph() const { return *graph_; }

 private:
  std::unique_ptr<Graph> graph_;  // on the heap: the interpreter keeps a pointer to it
  Interpreter interpreter_;
};

// real = scale * (q - zero_point), as the engine defines it.
inline float dequantize_value(std::int8_t q, const QuantParams& p) {
  return p.scale * static_cast<float>(static_cast<std::int32_t>(q) - p.zero_point);
}

}  // namespace uno::nn
