// The integer constants a layer needs at run time, derived once at
// configure time from the float scales: per-channel multipliers and the
// fused activation's clamp.
#pragma once

#include <cstddef>
#include <span>

#include "nn/fixed_point.hpp"
#include "nn/graph.hpp"

namespace uno::nn {

// How many multipliers the layer needs (0 for pooling).
std::size_t multiplier_count(const Layer& layer, const Graph& graph);

// Fills out (multiplier_count entries).
void compute_multipliers(const Layer& layer, const Graph& graph, std::span<QuantizedMultiplier> out);

}  // namespace uno::nn
