// The model file's constants and the weight-block sizes a layer implies
// (shared by the writer and the loader, so they cannot disagree). The layout
// is documented in src/nn/README.md.
#pragma once

#include <cstddef>
#include <cstdint>

#include "nn/graph.hpp"

namespace uno::nn {

inline constexpr std::uint8_t kModelMagic[4] = {'U', 'N', 'N', 'M'};
inline constexpr std::uint16_t kModelVersion = 1;
inline constexpr std::size_t kModelHeaderBytes = 12;  // magic, version, flags, payload bytes
inline constexpr std::size_t kModelChecksumBytes = 4;
inline constexpr std::size_t kLayerParams = 4;  // kernel, stride, pad, max displacement

// A weight block: rows x per_row int8 weights, one scale and (optional)
// bias per row.
struct WeightBlockSize {
  std::int64_t weights = 0;
  std::int64_t rows = 0;
};

// Number of weight blocks of a layer kind: 0, 1, or 2 (GRU: input, recurrent).
int weight_block_count(LayerKind kind);

// The size block `block` of `layer` must have, from the graph's shapes.
WeightBlockSize expected_block_size(const Layer& layer, const Graph& graph, int block);

bool known_layer_kind(std::uint8_t kind);

}  // namespace uno::nn
