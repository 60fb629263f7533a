// One layer of the int8 graph: gathers the tensor views and constants the
// kernel needs and calls it. Used by Interpreter::invoke(); allocates nothing.
#pragma once

#include <cstdint>
#include <span>

#include "nn/fixed_point.hpp"
#include "nn/graph.hpp"
#include "nn/op_params.hpp"

namespace uno::nn {

struct LayerRun {
  const Graph* graph = nullptr;
  std::span<std::int8_t* const> data;  // per tensor, into the arena
  const QuantizedMultiplier* multipliers = nullptr;
  ActivationRange range;
};

void run_int8_layer(const Layer& layer, const LayerRun& run);

}  // namespace uno::nn
