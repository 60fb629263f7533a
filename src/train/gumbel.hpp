// Gumbel-Softmax samples with the straight-through estimator (Jang et al.
// 2017; Maddison et al. 2017), for the MoE's gate (categorical, one expert
// per pair) and graph (binary keep / drop per pair), and the gate's
// load-balancing term. The noise comes from a generator the caller seeds
// (a pure function of seed and step in training), never from torch's
// global one.
#pragma once

#include <torch/torch.h>

namespace uno::train {

struct GumbelSample {
  torch::Tensor hard;  // forward: exactly one-hot (or 0 / 1); backward: the soft sample's gradient
  torch::Tensor soft;  // the relaxed sample
};

// logits [P, K] -> softmax((logits + g) / tau) with g = -log(-log U),
// U ~ U(0, 1); hard = one_hot(argmax) - soft.detach() + soft.
GumbelSample gumbel_softmax(const torch::Tensor& logits, double tau, at::Generator& generator);

// A Bernoulli keep decision per logit [P]: sigmoid((logit + log U - log(1 - U)) / tau)
// (the difference of two Gumbel variables is logistic); hard = soft > 0.5.
GumbelSample binary_gumbel(const torch::Tensor& logits, double tau, at::Generator& generator);

// Squared coefficient of variation of the experts' usage: usage_k = sum over
// pairs of probabilities[:, k]; var(usage) / mean(usage)^2 (population
// variance). 0 when every expert gets the same share; its gradient lowers
// the probabilities of the over-used experts (Shazeer et al. 2017's
// importance loss).
torch::Tensor usage_cv_squared(const torch::Tensor& probabilities);

}  // namespace uno::train
