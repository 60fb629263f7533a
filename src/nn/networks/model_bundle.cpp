#include "nn/networks/model_bundle.hpp"

#include "nn/byte_io.hpp"
#include "nn/model_format.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/gate.hpp"
#include "nn/networks/graph_scorer.hpp"
#include "nn/networks/pair_correlation.hpp"

namespace uno::nn {
namespace {

constexpr std::array<const char*, 5> kFixedNames = {"encoder", "pair", "gate", "graph", "depth"};

// Expert k is allowed only for k <= the model's learned expert count.
bool slot_allowed(std::int32_t slot, std::int32_t learned_experts) {
  return slot < static_cast<std::int32_t>(BundleSlot::kExpert1) || slot < expert_slot(learned_experts + 1);
}

BundleStatus bundle_fail(ErrorKind kind, const char* what, std::int64_t offset, const char* network = "") {
  return {fail(kind, what, static_cast<std::int32_t>(offset)), network, ""};
}

}  // namespace

std::int32_t bundle_slot(std::string_view name) {
  for (std::size_t i = 0; i < kFixedNames.size(); ++i) {
    if (name == kFixedNames[i]) return static_cast<std::int32_t>(i);
  }
  for (std::int32_t k = 1; k <= networks::kMaxLearnedExperts; ++k) {
    if (name == networks::expert_name(k)) return expert_slot(k);
  }
  return -1;
}

const char* bundle_slot_name(std::int32_t slot) {
  if (slot >= 0 && slot < static_cast<std::int32_t>(kFixedNames.size())) {
    return kFixedNames[static_cast<std::size_t>(slot)];
  }
  return networks::expert_name(slot - static_cast<std::int32_t>(BundleSlot::kExpert1) + 1);
}

std::int32_t ModelBundle::network_count() const {
  std::int32_t n = 0;
  for (const bool p : present_) n += p ? 1 : 0;
  return n;
}

NetworkSpec bundle_spec(std::int32_t slot, std::int32_t learned_experts, const Shape& in) {
  switch (static_cast<BundleSlot>(slot)) {
    case BundleSlot::kEncoder: return networks::encoder_spec(in.h, in.w);
    case BundleSlot::kPair: return networks::pair_correlation_spec(in.h, in.w);
    case BundleSlot::kGate: return networks::gate_spec(learned_experts, in.h, in.w);
    case BundleSlot::kGraph: return networks::graph_scorer_spec();
    case BundleSlot::kDepth: return networks::depth_prior_spec(in.h, in.w);
    default: break;
  }
  return networks::pose_expert_spec(slot - static_cast<std::int32_t>(BundleSlot::kExpert1) + 1, in.h, in.w);
}

namespace {

// The slot of a name as recorded, or the reason it cannot be one.
BundleStatus check_name(std::string_view name, std::int32_t learned_experts, const ModelBundle& bundle,
                        std::int64_t offset, std::int32_t& slot) {
  slot = bundle_slot(name);
  if (slot < 0) return bundle_fail(ErrorKind::kBadParams, "unknown network name", offset);
  const char* canonical = bundle_slot_name(slot);
  if (bundle.has(slot)) return bundle_fail(ErrorKind::kBadParams, "network recorded twice", offset, canonical);
  if (!slot_allowed(slot, learned_experts)) {
    return bundle_fail(ErrorKind::kBadParams, "expert index above the model's learned expert count", offset, canonical);
  }
  return {};
}

// A loaded network against its definition at its recorded input size.
BundleStatus check_against_spec(std::int32_t slot, std::int32_t learned_experts, const Graph& graph) {
  const char* name = bundle_slot_name(slot);
  const NetworkSpec spec = bundle_spec(slot, learned_experts, graph.tensor(graph.inputs()[0]).shape);
  if (!spec.status.ok()) return {spec.status, name, "input size the network definition cannot take"};
  const SpecMismatch m = check_graph(spec, graph);
  return {m.status, name, m.layer};
}

}  // namespace

BundleStatus load_model_bundle(std::span<const std::uint8_t> bytes, ModelBundle& bundle) {
  bundle = ModelBundle{};
  if (bytes.size() >= 6 && bytes[4] == 1 && bytes[5] == 0) {
    return bundle_fail(ErrorKind::kBadVersion,
                       "format version 1 holds one unnamed network; a UNO model is version 3 (write_model_bundle)", 4);
  }
  if (bytes.size() >= 6 && bytes[4] == 2 && bytes[5] == 0) {
    return bundle_fail(ErrorKind::kBadVersion,
                       "format version 2 predates the pose experts' output convention; retrain with this uno-train", 4);
  }
  std::span<const std::uint8_t> payload;
  if (Status s = check_model_envelope(bytes, kModelBundleVersion, payload); !s.ok()) return {s};
  ByteReader r(payload, kModelHeaderBytes);
  std::uint16_t experts = 0;
  std::uint16_t count = 0;
  if (!r.u16(experts) || !r.u16(count)) return bundle_fail(ErrorKind::kTruncated, "bundle header", r.file_offset());
  if (experts > networks::kMaxLearnedExperts) {
    return bundle_fail(ErrorKind::kCapacity, "learned expert count above kMaxLearnedExperts", kModelHeaderBytes);
  }
  if (count == 0 || count > kBundleSlots) {
    return bundle_fail(ErrorKind::kCapacity, "network count is 0 or above the networks a model can hold",
                       kModelHeaderBytes + 2);
  }
  bundle.learned_experts_ = experts;
  for (std::uint16_t i = 0; i < count; ++i) {
    const std::int64_t at = static_cast<std::int64_t>(r.file_offset());
    std::uint8_t name_bytes = 0;
    std::span<const std::uint8_t> name;
    if (!r.u8(name_bytes) || !r.view(name_bytes, name)) return bundle_fail(ErrorKind::kTruncated, "network name", at);
    std::int32_t slot = -1;
    const std::string_view name_view(reinterpret_cast<const char*>(name.data()), name.size());
    if (BundleStatus s = check_name(name_view, experts, bundle, at, slot); !s.ok()) return s;
    const char* canonical = bundle_slot_name(slot);
    std::uint32_t body_bytes = 0;
    std::span<const std::uint8_t> body;
    if (!r.u32(body_bytes)) {
      return bundle_fail(ErrorKind::kTruncated, "network body length", r.file_offset(), canonical);
    }
    const std::size_t body_at = r.file_offset();
    if (!r.view(body_bytes, body)) return bundle_fail(ErrorKind::kTruncated, "network body", body_at, canonical);
    Model& model = bundle.models_[static_cast<std::size_t>(slot)];
    if (Status s = load_graph_body(body, body_at, model); !s.ok()) return {s, canonical, ""};
    if (BundleStatus s = check_against_spec(slot, experts, model.graph()); !s.ok()) return s;
    bundle.present_[static_cast<std::size_t>(slot)] = true;
  }
  if (r.remaining() != 0) {
    return bundle_fail(ErrorKind::kBadParams, "payload continues after the last network", r.file_offset());
  }
  return {};
}

BundleStatus write_model_bundle(std::int32_t learned_experts, std::span<const BundleNetwork> networks,
                                std::vector<std::uint8_t>& out) {
  out.clear();
  if (learned_experts < 0 || learned_experts > networks::kMaxLearnedExperts) {
    return bundle_fail(ErrorKind::kCapacity, "learned expert count outside 0 .. kMaxLearnedExperts", -1);
  }
  if (networks.empty() || networks.size() > static_cast<std::size_t>(kBundleSlots)) {
    return bundle_fail(ErrorKind::kCapacity, "no networks, or more than a model can hold", -1);
  }
  std::vector<std::uint8_t> payload;
  ByteWriter w(payload);
  w.u16(static_cast<std::uint16_t>(learned_experts));
  w.u16(static_cast<std::uint16_t>(networks.size()));
  std::array<bool, kBundleSlots> written{};
  for (const BundleNetwork& n : networks) {
    const std::string_view name = n.spec->name;
    const std::int32_t slot = bundle_slot(name);
    if (slot < 0) return bundle_fail(ErrorKind::kBadParams, "unknown network name", -1, n.spec->name);
    if (written[static_cast<std::size_t>(slot)]) {
      return bundle_fail(ErrorKind::kBadParams, "network given twice", -1, n.spec->name);
    }
    if (!slot_allowed(slot, learned_experts)) {
      return bundle_fail(ErrorKind::kBadParams, "expert index above the learned expert count", -1, n.spec->name);
    }
    written[static_cast<std::size_t>(slot)] = true;
    Graph graph;
    if (Status s = build_graph(*n.spec, *n.values, graph); !s.ok()) return {s, bundle_slot_name(slot), ""};
    if (BundleStatus s = check_against_spec(slot, learned_experts, graph); !s.ok()) return s;
    w.u8(static_cast<std::uint8_t>(name.size()));
    for (const char c : name) w.u8(static_cast<std::uint8_t>(c));
    std::vector<std::uint8_t> body;
    append_graph_body(graph, body);
    w.u32(static_cast<std::uint32_t>(body.size()));
    payload.insert(payload.end(), body.begin(), body.end());
  }
  out = wrap_model_payload(kModelBundleVersion, payload);
  return {};
}

}  // namespace uno::nn
