#include "nn/byte_io.hpp"
#include "nn/crc32.hpp"
#include "nn/model.hpp"
#include "nn/model_format.hpp"

namespace uno::nn {
namespace {

void write_shape_quant(ByteWriter& w, const TensorDesc& t) {
  w.i32(t.shape.h);
  w.i32(t.shape.w);
  w.i32(t.shape.c);
  w.f32(t.quant.scale);
  w.i32(t.quant.zero_point);
}

void write_block(ByteWriter& w, const Weights& weights, WeightBlockSize size) {
  w.u32(static_cast<std::uint32_t>(size.weights));
  w.u32(static_cast<std::uint32_t>(size.rows));
  w.u8(weights.bias != nullptr ? 1 : 0);
  for (std::int64_t i = 0; i < size.weights; ++i) w.u8(static_cast<std::uint8_t>(weights.data[i]));
  for (std::int64_t r = 0; r < size.rows; ++r) w.f32(weights.scales[r]);
  if (weights.bias == nullptr) return;
  for (std::int64_t r = 0; r < size.rows; ++r) w.i32(weights.bias[r]);
}

void write_layer(ByteWriter& w, const Layer& layer, const Graph& graph) {
  w.u8(static_cast<std::uint8_t>(layer.kind));
  w.u8(static_cast<std::uint8_t>(layer.activation));
  w.u8(static_cast<std::uint8_t>(layer.input_count));
  w.u8(0);
  for (std::int32_t k = 0; k < layer.input_count; ++k) w.i32(layer.inputs[static_cast<std::size_t>(k)]);
  const bool pool = layer.kind == LayerKind::kMaxPool || layer.kind == LayerKind::kAveragePool ||
                    layer.kind == LayerKind::kGlobalAveragePool;
  w.i32(pool ? layer.pool.kernel : layer.conv.kernel);
  w.i32(pool ? layer.pool.stride : layer.conv.stride);
  w.i32(pool ? layer.pool.pad : layer.conv.pad);
  w.i32(layer.max_displacement);
  write_shape_quant(w, graph.tensor(layer.output));
  for (int b = 0; b < weight_block_count(layer.kind); ++b) {
    write_block(w, b == 0 ? layer.weights : layer.recurrent, expected_block_size(layer, graph, b));
  }
}

}  // namespace

void append_graph_body(const Graph& graph, std::vector<std::uint8_t>& out) {
  ByteWriter w(out);
  w.u16(static_cast<std::uint16_t>(graph.inputs().size()));
  for (const std::int32_t t : graph.inputs()) write_shape_quant(w, graph.tensor(t));
  w.u16(static_cast<std::uint16_t>(graph.layers().size()));
  for (const Layer& layer : graph.layers()) write_layer(w, layer, graph);
  w.u16(static_cast<std::uint16_t>(graph.outputs().size()));
  for (const std::int32_t t : graph.outputs()) w.i32(t);
}

std::vector<std::uint8_t> write_model(const Graph& graph) {
  std::vector<std::uint8_t> payload;
  append_graph_body(graph, payload);
  return wrap_model_payload(kModelVersion, payload);
}

std::vector<std::uint8_t> wrap_model_payload(std::uint16_t version, std::span<const std::uint8_t> payload) {
  std::vector<std::uint8_t> file(kModelMagic, kModelMagic + 4);
  ByteWriter h(file);
  h.u16(version);
  h.u16(0);  // flags, reserved
  h.u32(static_cast<std::uint32_t>(payload.size()));
  file.insert(file.end(), payload.begin(), payload.end());
  h.u32(crc32(file));
  return file;
}

}  // namespace uno::nn
