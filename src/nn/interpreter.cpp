#include "nn/interpreter.hpp"

#include "nn/arena_planner.hpp"
#include "nn/layer_requant.hpp"
#include "nn/op_dispatch.hpp"
#include "nn/requantize.hpp"

namespace uno::nn {
namespace {

// Step 0 is "before the first layer" (graph inputs are written then);
// layer i runs at step i + 1; outputs stay alive to the last step.
std::array<BufferLifetime, kMaxTensors> tensor_lifetimes(const Graph& graph) {
  std::array<BufferLifetime, kMaxTensors> life{};
  const auto layers = graph.layers();
  const auto end = static_cast<std::int32_t>(layers.size());
  for (std::size_t t = 0; t < graph.tensors().size(); ++t) {
    life[t].bytes = static_cast<std::size_t>(graph.tensors()[t].shape.elements());
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto step = static_cast<std::int32_t>(i) + 1;
    life[static_cast<std::size_t>(layers[i].output)].first = step;
    life[static_cast<std::size_t>(layers[i].output)].last = step;
    for (std::int32_t k = 0; k < layers[i].input_count; ++k) {
      life[static_cast<std::size_t>(layers[i].inputs[static_cast<std::size_t>(k)])].last = step;
    }
  }
  for (const std::int32_t t : graph.outputs()) life[static_cast<std::size_t>(t)].last = end;
  return life;
}

}  // namespace

Status Interpreter::plan_arena_offsets(const Graph& graph) {
  const auto life = tensor_lifetimes(graph);
  const std::size_t n = graph.tensors().size();
  const std::size_t bytes = plan_arena(std::span(life.data(), n), std::span(offsets_.data(), n));
  arena_.assign(bytes, 0);
  for (std::size_t t = 0; t < n; ++t) data_[t] = arena_.data() + offsets_[t];
  return ok_status();
}

void Interpreter::plan_constants(const Graph& graph) {
  std::size_t total = 0;
  for (const Layer& layer : graph.layers()) total += multiplier_count(layer, graph);
  multipliers_.assign(total, QuantizedMultiplier{});
  std::size_t offset = 0;
  const auto layers = graph.layers();
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const std::size_t count = multiplier_count(layers[i], graph);
    compute_multipliers(layers[i], graph, std::span(multipliers_.data() + offset, count));
    plans_[i] = {offset, activation_range(layers[i].activation, graph.tensor(layers[i].output).quant)};
    offset += count;
  }
}

Status Interpreter::configure(const Graph& graph) {
  graph_ = nullptr;
  if (!graph.status().ok()) return graph.status();
  if (graph.layers().empty()) return fail(ErrorKind::kBadParams, "graph has no layers");
  if (graph.outputs().empty()) return fail(ErrorKind::kBadParams, "graph has no outputs");
  const Status planned = plan_arena_offsets(graph);
  if (!planned.ok()) return planned;
  plan_constants(graph);
  graph_ = &graph;
  return ok_status();
}

Status Interpreter::invoke() {
  if (graph_ == nullptr) return fail(ErrorKind::kNotConfigured, "invoke() before a successful configure()");
  const auto layers = graph_->layers();
  const std::span<std::int8_t* const> data(data_.data(), graph_->tensors().size());
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const LayerRun run{graph_, data, multipliers_.data() + plans_[i].multiplier_offset, plans_[i].range};
    run_int8_layer(layers[i], run);
  }
  return ok_status();
}

std::span<std::int8_t> Interpreter::tensor(std::int32_t t) {
  const auto i = static_cast<std::size_t>(t);
  return {data_[i], static_cast<std::size_t>(graph_->tensor(t).shape.elements())};
}

std::span<const std::int8_t> Interpreter::tensor(std::int32_t t) const {
  const auto i = static_cast<std::size_t>(t);
  return {data_[i], static_cast<std::size_t>(graph_->tensor(t).shape.elements())};
}

}  // namespace uno::nn
