// One trained network (a SpecModule's float parameters) -> the engine's
// int8 weights and quantisation: weights symmetric int8 with one scale per
// output channel (max |w| / 127 of the channel: the whole channel fits and
// there is no zero point to carry), int32 biases at input scale * weight
// scale, activations at their calibrated ranges (calibration.hpp). Tensors
// the engine gives a fixed quantisation keep it: GRU states (1/128, 0),
// pools, upsampling and the grid pool (their input's), and the inputs the
// caller fixes (the image at 1/255, -128; an input copied from another
// network at that network's output quantisation).
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <vector>

#include "nn/networks/build_graph.hpp"
#include "train/calibration.hpp"
#include "train/spec_module.hpp"

namespace uno::train {

// A network's int8 values, owning the weight arrays its NetworkValues borrow.
struct QuantisedNetwork {
  nn::NetworkSpec spec;
  nn::NetworkValues values;
  std::vector<nn::QuantParams> tensor_quant;  // every tensor's, as the engine will see it
  std::deque<std::vector<std::int8_t>> weights;
  std::deque<std::vector<float>> scales;
  std::deque<std::vector<std::int32_t>> biases;
};

using InputQuants = std::array<std::optional<nn::QuantParams>, nn::kMaxGraphInputs>;

// input_quant[i] fixes input i (GRU state inputs are fixed anyway); the
// other inputs and every calibrated tensor come from `recorder`.
std::unique_ptr<QuantisedNetwork> quantise_network(const SpecModuleImpl& module, const ActivationRecorder& recorder,
                                                   RangeStatistic statistic, const InputQuants& input_quant);

}  // namespace uno::train
