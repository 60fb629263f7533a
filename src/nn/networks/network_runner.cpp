#include "nn/networks/network_runner.hpp"

namespace uno::nn {

Status NetworkRunner::configure(const NetworkSpec& spec, const NetworkValues& values) {
  graph_.reset();
  auto graph = std::make_unique<Graph>();
  UNO_NN_TRY(build_graph(spec, values, *graph));
  UNO_NN_TRY(interpreter_.configure(*graph));
  graph_ = std::move(graph);
  return ok_status();
}

std::span<std::int8_t> NetworkRunner::input(std::int32_t i) {
  return interpreter_.tensor(graph_->inputs()[static_cast<std::size_t>(i)]);
}

std::span<const std::int8_t> NetworkRunner::output(std::int32_t i) const {
  return interpreter_.tensor(graph_->outputs()[static_cast<std::size_t>(i)]);
}

const TensorDesc& NetworkRunner::input_desc(std::int32_t i) const {
  return graph_->tensor(graph_->inputs()[static_cast<std::size_t>(i)]);
}

const TensorDesc& NetworkRunner::output_desc(std::int32_t i) const {
  return graph_->tensor(graph_->outputs()[static_cast<std::size_t>(i)]);
}

}  // namespace uno::nn
