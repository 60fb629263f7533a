// The Gumbel-Softmax temperature of the MoE's gate and graph as a pure
// function of the step (torch-free): a resumed run anneals exactly as one
// that never stopped, and nothing about it needs a checkpoint.
//
// tau(step) = start * (end / start)^(step / anneal_steps), held at `end`
// after anneal_steps: the exponential decay of Jang et al. (2017), with the
// floor they use so that the samples never become pure argmax noise-free
// choices during training (the runtime's hard argmax is tau -> 0).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace uno::train {

struct TemperatureSchedule {
  double start = 1.0;
  double end = 0.5;
  std::int64_t anneal_steps = 2000;
};

inline double temperature(const TemperatureSchedule& s, std::int64_t step) {
  if (s.anneal_steps <= 0 || step >= s.anneal_steps) return s.end;
  const double progress = static_cast<double>(std::max<std::int64_t>(step, 0)) / static_cast<double>(s.anneal_steps);
  return s.start * std::pow(s.end / s.start, progress);
}

}  // namespace uno::train
