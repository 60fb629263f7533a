// ModelBundle: one UNO model file holding every network (encoder, pair,
// expert1..N, gate, graph, depth; any subset), format version 3
// (src/nn/README.md). The reader checks the envelope and the CRC, then each
// network's records (as a version-1 body) and that its graph is exactly its
// NetworkSpec at the recorded input size; the writer builds each graph from
// a spec and its values, so it cannot write a file the reader rejects.
// Load time only: both allocate.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "nn/model.hpp"
#include "nn/networks/build_graph.hpp"
#include "nn/networks/pose_expert.hpp"

namespace uno::nn {

// 3: the pose experts' output convention (pose_expert.hpp); 2 read rotations in radians.
inline constexpr std::uint16_t kModelBundleVersion = 3;
inline constexpr std::size_t kMaxNetworkNameBytes = 15;

// The networks a bundle may hold, one slot each.
enum class BundleSlot : std::uint8_t { kEncoder, kPair, kGate, kGraph, kDepth, kExpert1 };
inline constexpr std::int32_t kBundleSlots = static_cast<std::int32_t>(BundleSlot::kExpert1) +
                                             networks::kMaxLearnedExperts;

// The slot of a network name ("encoder", "expert3", ...), -1 for an unknown one.
std::int32_t bundle_slot(std::string_view name);
const char* bundle_slot_name(std::int32_t slot);
inline std::int32_t expert_slot(std::int32_t k) { return static_cast<std::int32_t>(BundleSlot::kExpert1) + k - 1; }

// A failure of the bundle's reader or writer: the check, and the network
// and layer concerned ("" when the file as a whole).
struct BundleStatus {
  Status status;
  const char* network = "";
  const char* layer = "";
  bool ok() const { return status.ok(); }
};

class ModelBundle {
 public:
  // Learned experts the model was trained with (N; the gate has N + 1 logits).
  std::int32_t learned_experts() const { return learned_experts_; }
  bool has(std::int32_t slot) const { return present_[static_cast<std::size_t>(slot)]; }
  // The network's weights and quantisation (borrowed from this bundle); has(slot) must hold.
  NetworkValues values(std::int32_t slot) const { return values_of(models_[static_cast<std::size_t>(slot)].graph()); }
  const Graph& graph(std::int32_t slot) const { return models_[static_cast<std::size_t>(slot)].graph(); }
  std::int32_t network_count() const;

 private:
  friend BundleStatus load_model_bundle(std::span<const std::uint8_t> bytes, ModelBundle& bundle);
  std::int32_t learned_experts_ = 0;
  std::array<Model, kBundleSlots> models_;
  std::array<bool, kBundleSlots> present_{};
};

// Replaces `bundle` with the one in `bytes` (which may be freed after). A
// version-1 file (one unnamed network) is rejected: nothing says which
// network it is.
BundleStatus load_model_bundle(std::span<const std::uint8_t> bytes, ModelBundle& bundle);

// What the trainer's exporter hands the writer: per network its spec (at
// the size it was trained on; spec.name names it) and its values (borrowed).
struct BundleNetwork {
  const NetworkSpec* spec = nullptr;
  const NetworkValues* values = nullptr;
};

// The file of `networks` (each name at most once) for a model of
// `learned_experts` experts, into `out` (replaced). Fails, naming the
// network, when a spec is not one the reader accepts or its values do not
// build.
BundleStatus write_model_bundle(std::int32_t learned_experts, std::span<const BundleNetwork> networks,
                                std::vector<std::uint8_t>& out);

// The spec a network of `slot` must match, at the size of its first input `in`.
NetworkSpec bundle_spec(std::int32_t slot, std::int32_t learned_experts, const Shape& in);

}  // namespace uno::nn
