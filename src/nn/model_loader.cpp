#include <array>
#include <cmath>

#include "nn/byte_io.hpp"
#include "nn/crc32.hpp"
#include "nn/model.hpp"
#include "nn/model_format.hpp"

namespace uno::nn {

// One layer record as read, before the graph checks it.
struct LayerRecord {
  std::uint8_t kind = 0;
  std::uint8_t activation = 0;
  std::uint8_t input_count = 0;
  std::array<std::int32_t, kMaxLayerInputs> inputs{};
  std::array<std::int32_t, kLayerParams> params{};
  TensorDesc output;
  std::array<Weights, 2> blocks{};
  std::array<WeightBlockSize, 2> sizes{};
};

class ModelLoader {
 public:
  ModelLoader(Model& model, std::span<const std::uint8_t> payload, std::size_t file_offset)
      : m_(model), r_(payload, file_offset) {
    m_.weights_.reserve(payload.size());
    m_.scales_.reserve(payload.size() / 4 + 1);
    m_.biases_.reserve(payload.size() / 4 + 1);
  }

  Status load() {
    Status s = read_inputs();
    if (s.ok()) s = read_layers();
    if (s.ok()) s = read_outputs();
    if (s.ok() && r_.remaining() != 0) s = fail(ErrorKind::kBadParams, "payload continues after the output list", at());
    if (s.ok() && !m_.graph_.status().ok()) s = m_.graph_.status();
    return s;
  }

 private:
  std::int32_t at() const { return static_cast<std::int32_t>(r_.file_offset()); }
  Status truncated(const char* what) const { return fail(ErrorKind::kTruncated, what, at()); }

  bool read_shape_quant(TensorDesc& t) {
    return r_.i32(t.shape.h) && r_.i32(t.shape.w) && r_.i32(t.shape.c) && r_.f32(t.quant.scale) &&
           r_.i32(t.quant.zero_point);
  }

  Status read_inputs() {
    std::uint16_t n = 0;
    if (!r_.u16(n)) return truncated("input count");
    if (n == 0 || n > kMaxGraphInputs)
      return fail(ErrorKind::kCapacity, "input count is 0 or above kMaxGraphInputs", at());
    for (std::uint16_t i = 0; i < n; ++i) {
      TensorDesc t;
      if (!read_shape_quant(t)) return truncated("input shape and quantisation");
      if (m_.graph_.add_input(t.shape, t.quant) < 0) return m_.graph_.status();
    }
    return ok_status();
  }

  Status read_outputs() {
    std::uint16_t n = 0;
    if (!r_.u16(n)) return truncated("output count");
    if (n == 0 || n > kMaxGraphOutputs)
      return fail(ErrorKind::kCapacity, "output count is 0 or above kMaxGraphOutputs", at());
    for (std::uint16_t i = 0; i < n; ++i) {
      std::int32_t t = 0;
      if (!r_.i32(t)) return truncated("output tensor index");
      m_.graph_.mark_output(t);
      if (!m_.graph_.status().ok()) return m_.graph_.status();
    }
    return ok_status();
  }

  Status read_block(LayerRecord& rec, int b) {
    std::uint32_t n = 0;
    std::uint32_t rows = 0;
    std::uint8_t has_bias = 0;
    if (!r_.u32(n) || !r_.u32(rows) || !r_.u8(has_bias)) return truncated("weight block header");
    const std::uint64_t need = n + std::uint64_t{rows} * 4u * (has_bias != 0 ? 2u : 1u);
    if (has_bias > 1) return fail(ErrorKind::kBadParams, "weight block bias flag is not 0 or 1", at());
    if (need > r_.remaining()) return truncated("weight block data");
    std::span<const std::uint8_t> raw;
    (void)r_.view(n, raw);
    const std::size_t w0 = m_.weights_.size();
    for (const std::uint8_t v : raw) m_.weights_.push_back(static_cast<std::int8_t>(v));
    const std::size_t s0 = m_.scales_.size();
    for (std::uint32_t i = 0; i < rows; ++i) {
      float scale = 0.0f;
      (void)r_.f32(scale);
      if (!(scale > 0.0f) || !std::isfinite(scale))
        return fail(ErrorKind::kBadQuant, "weight scale is not positive and finite", at());
      m_.scales_.push_back(scale);
    }
    const std::size_t b0 = m_.biases_.size();
    for (std::uint32_t i = 0; has_bias != 0 && i < rows; ++i) {
      std::int32_t v = 0;
      (void)r_.i32(v);
      m_.biases_.push_back(v);
    }
    rec.blocks[static_cast<std::size_t>(b)] = {m_.weights_.data() + w0, m_.scales_.data() + s0,
                                               has_bias != 0 ? m_.biases_.data() + b0 : nullptr};
    rec.sizes[static_cast<std::size_t>(b)] = {n, rows};
    return ok_status();
  }

  Status read_record(LayerRecord& rec) {
    std::uint8_t reserved = 0;
    if (!r_.u8(rec.kind) || !r_.u8(rec.activation) || !r_.u8(rec.input_count) || !r_.u8(reserved)) {
      return truncated("layer record header");
    }
    if (!known_layer_kind(rec.kind)) return fail(ErrorKind::kBadLayerKind, "unknown layer kind", at());
    if (rec.activation > 2 || reserved != 0) return fail(ErrorKind::kBadParams, "activation or reserved byte", at());
    if (rec.input_count < 1 || rec.input_count > kMaxLayerInputs) {
      return fail(ErrorKind::kBadParams, "layer input count out of range", at());
    }
    for (std::uint8_t k = 0; k < rec.input_count; ++k) {
      if (!r_.i32(rec.inputs[k])) return truncated("layer inputs");
    }
    for (auto& p : rec.params) {
      if (!r_.i32(p)) return truncated("layer parameters");
    }
    if (!read_shape_quant(rec.output)) return truncated("layer output shape and quantisation");
    const int blocks = weight_block_count(static_cast<LayerKind>(rec.kind));
    for (int b = 0; b < blocks; ++b) UNO_NN_TRY(read_block(rec, b));
    return ok_status();
  }

  std::int32_t add(const LayerRecord& rec) {
    Graph& g = m_.graph_;
    const auto kind = static_cast<LayerKind>(rec.kind);
    const auto act = static_cast<Activation>(rec.activation);
    const std::int32_t x = rec.inputs[0];
    const ConvGeometry conv{rec.params[0], rec.params[1], rec.params[2]};
    const PoolGeometry pool{rec.params[0], rec.params[1], rec.params[2]};
    switch (kind) {
      case LayerKind::kConv2d: return g.add_conv2d(x, rec.output.shape.c, conv, act, rec.blocks[0], rec.output.quant);
      case LayerKind::kDepthwiseConv2d: return g.add_depthwise_conv2d(x, conv, act, rec.blocks[0], rec.output.quant);
      case LayerKind::kLinear: return g.add_linear(x, rec.output.shape.c, act, rec.blocks[0], rec.output.quant);
      case LayerKind::kMaxPool: return g.add_max_pool(x, pool);
      case LayerKind::kAveragePool: return g.add_average_pool(x, pool);
      case LayerKind::kGlobalAveragePool: return g.add_global_average_pool(x, rec.output.quant);
      case LayerKind::kConcatenation:
        return g.add_concatenation(std::span(rec.inputs.data(), rec.input_count), rec.output.quant);
      case LayerKind::kGru:
        return g.add_gru(x, rec.inputs[1], rec.output.shape.c, GruWeights{rec.blocks[0], rec.blocks[1]});
      case LayerKind::kCorrelation: return g.add_correlation(x, rec.inputs[1], rec.params[3], rec.output.quant);
      case LayerKind::kUpsample2x: return g.add_upsample2x(x);
      case LayerKind::kGridPool: return g.add_grid_pool(x, rec.output.shape.h, rec.output.shape.w);
    }
    return -1;
  }

  static int inputs_of(LayerKind kind) {
    if (kind == LayerKind::kGru || kind == LayerKind::kCorrelation) return 2;
    return kind == LayerKind::kConcatenation ? -1 : 1;
  }

  Status read_layers() {
    std::uint16_t n = 0;
    if (!r_.u16(n)) return truncated("layer count");
    if (n == 0 || n > kMaxLayers) return fail(ErrorKind::kCapacity, "layer count is 0 or above kMaxLayers", at());
    for (std::int32_t i = 0; i < n; ++i) {
      LayerRecord rec;
      UNO_NN_TRY(read_record(rec));
      const int want = inputs_of(static_cast<LayerKind>(rec.kind));
      if (want > 0 && rec.input_count != want)
        return fail(ErrorKind::kBadParams, "input count does not fit the layer kind", i);
      const std::int32_t out = add(rec);
      if (out < 0) return m_.graph_.status();
      const TensorDesc& made = m_.graph_.tensor(out);
      if (!(made.shape == rec.output.shape) || !(made.quant == rec.output.quant)) {
        return fail(ErrorKind::kBadShape, "recorded output shape or quantisation differs from what the layer implies",
                    i);
      }
      const Layer& layer = m_.graph_.layers()[static_cast<std::size_t>(i)];
      for (int b = 0; b < weight_block_count(layer.kind); ++b) {
        const WeightBlockSize want_size = expected_block_size(layer, m_.graph_, b);
        const WeightBlockSize& got = rec.sizes[static_cast<std::size_t>(b)];
        if (got.weights != want_size.weights || got.rows != want_size.rows) {
          return fail(ErrorKind::kBadShape, "weight block size does not match the layer's shapes", i);
        }
      }
    }
    return ok_status();
  }

  Model& m_;
  ByteReader r_;
};

Status check_model_envelope(std::span<const std::uint8_t> bytes, std::uint16_t expected_version,
                            std::span<const std::uint8_t>& payload) {
  if (bytes.size() < kModelHeaderBytes + kModelChecksumBytes)
    return fail(ErrorKind::kTruncated, "shorter than header and checksum", static_cast<std::int32_t>(bytes.size()));
  for (std::size_t i = 0; i < 4; ++i) {
    if (bytes[i] != kModelMagic[i]) return fail(ErrorKind::kBadMagic, "not a uno nn model (magic UNNM)", 0);
  }
  ByteReader r(bytes.subspan(4), 4);
  std::uint16_t version = 0;
  std::uint16_t flags = 0;
  std::uint32_t length = 0;
  (void)(r.u16(version) && r.u16(flags) && r.u32(length));
  if (version != expected_version) {
    return fail(ErrorKind::kBadVersion,
                expected_version == kModelVersion ? "model format version is not 1"
                                                  : "model format version is not 2 (a UNO model of named networks)",
                4);
  }
  if (flags != 0) return fail(ErrorKind::kBadVersion, "model flags set that this engine does not know", 6);
  const std::uint64_t total = kModelHeaderBytes + std::uint64_t{length} + kModelChecksumBytes;
  if (bytes.size() < total)
    return fail(ErrorKind::kTruncated, "file shorter than its header announces",
                static_cast<std::int32_t>(bytes.size()));
  if (bytes.size() > total)
    return fail(ErrorKind::kTrailingBytes, "bytes after the checksum", static_cast<std::int32_t>(total));
  const std::size_t body = kModelHeaderBytes + length;
  ByteReader tail(bytes.subspan(body), body);
  std::uint32_t stored = 0;
  (void)tail.u32(stored);
  if (crc32(bytes.first(body)) != stored)
    return fail(ErrorKind::kBadChecksum, "CRC-32 does not match the file", static_cast<std::int32_t>(body));
  payload = bytes.subspan(kModelHeaderBytes, length);
  return ok_status();
}

Status load_model(std::span<const std::uint8_t> bytes, Model& model) {
  model = Model{};
  std::span<const std::uint8_t> payload;
  UNO_NN_TRY(check_model_envelope(bytes, kModelVersion, payload));
  return load_graph_body(payload, kModelHeaderBytes, model);
}

Status load_graph_body(std::span<const std::uint8_t> body, std::size_t file_offset, Model& model) {
  model = Model{};
  Status s = ModelLoader(model, body, file_offset).load();
  if (!s.ok()) model = Model{};
  return s;
}

}  // namespace uno::nn
