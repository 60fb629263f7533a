// Multiply-accumulates per invoke, per layer and for a whole graph: the cost
// measure printed beside each network's time (bench/). Pooling and
// concatenation count 0 (adds and copies only).
#pragma once

#include <cstdint>

#include "nn/graph.hpp"

namespace uno::nn {

std::int64_t layer_macs(const Layer& layer, const Graph& graph);
std::int64_t graph_macs(const Graph& graph);

}  // namespace uno::nn
