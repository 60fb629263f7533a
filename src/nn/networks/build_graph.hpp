// From a NetworkSpec to an nn::Graph, and back: build_graph() makes the
// engine's graph from a spec plus each layer's weights and quantisation (the
// exporter's and the runtime's path), check_graph() says whether a graph
// loaded from a model file is exactly the spec (naming the first layer that
// differs), and rebuild_graph() remakes a checked graph at another input
// size with the same weights (a camera whose aspect differs from the
// training frames'). Load-time only.
#pragma once

#include <array>

#include "nn/graph.hpp"
#include "nn/networks/network_spec.hpp"

namespace uno::nn {

// The values one spec layer needs. Weight-free layers use only `output`
// (and pools, upsampling and the grid pool not even that: they keep their
// input's quantisation). Everything is borrowed.
struct LayerValues {
  Weights weights;
  Weights recurrent;  // GRU only
  QuantParams output;
};

struct NetworkValues {
  std::array<QuantParams, kMaxGraphInputs> inputs{};  // GRU state inputs: ignored (kGruStateQuant)
  std::array<LayerValues, kMaxLayers> layers{};
};

Status build_graph(const NetworkSpec& spec, const NetworkValues& values, Graph& graph);

// The first difference between a graph and its spec.
struct SpecMismatch {
  Status status;           // ok when the graph is the spec
  const char* layer = "";  // the spec layer (or input) concerned, "" for the network as a whole
};

SpecMismatch check_graph(const NetworkSpec& spec, const Graph& graph);

// The values of a graph that check_graph() accepted.
NetworkValues values_of(const Graph& graph);

}  // namespace uno::nn
