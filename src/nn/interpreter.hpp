// Interpreter: runs a Graph in int8. configure() is the load-time step: it
// plans every tensor's place in one arena from the tensors' lifetimes,
// allocates the arena and the requantisation constants once, and checks
// the graph. invoke() then runs the layers in order and allocates nothing;
// it is deterministic (integer arithmetic only: same bits every run and on
// every platform).
//
// Ownership: the graph (and the weights it borrows) must outlive the
// interpreter. Graph inputs are written through tensor() before invoke();
// they may be overwritten by later layers once consumed, so only outputs
// are valid after invoke().
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "nn/fixed_point.hpp"
#include "nn/graph.hpp"
#include "nn/status.hpp"

namespace uno::nn {

class Interpreter {
 public:
  Interpreter() = default;
  Interpreter(const Interpreter&) = delete;  // data_ points into this arena
  Interpreter& operator=(const Interpreter&) = delete;
  Interpreter(Interpreter&&) = default;  // the arena's buffer moves with it: data_ stays valid
  Interpreter& operator=(Interpreter&&) = default;

  Status configure(const Graph& graph);
  Status invoke();

  // The arena bytes of tensor t (t must name a tensor of the graph).
  std::span<std::int8_t> tensor(std::int32_t t);
  std::span<const std::int8_t> tensor(std::int32_t t) const;
  std::size_t arena_bytes() const { return arena_.size(); }
  std::size_t tensor_offset(std::int32_t t) const { return offsets_[static_cast<std::size_t>(t)]; }

 private:
  struct LayerPlan {
    std::size_t multiplier_offset = 0;
    ActivationRange range;
  };

  Status plan_arena_offsets(const Graph& graph);
  void plan_constants(const Graph& graph);

  const Graph* graph_ = nullptr;
  std::vector<std::int8_t> arena_;                // sized once in configure()
  std::vector<QuantizedMultiplier> multipliers_;  // sized once in configure()
  std::array<std::size_t, kMaxTensors> offsets_{};
  std::array<std::int8_t*, kMaxTensors> data_{};
  std::array<LayerPlan, kMaxLayers> plans_{};
};

}  // namespace uno::nn
