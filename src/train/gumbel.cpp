#include "train/gumbel.hpp"

namespace uno::train {
namespace {

// Keeps log(U) and log(1 - U) finite.
constexpr double kTinyUniform = 1e-10;

torch::Tensor uniform_like(const torch::Tensor& x, at::Generator& generator) {
  return torch::rand(x.sizes(), generator, x.options()).clamp(kTinyUniform, 1.0 - kTinyUniform);
}

}  // namespace

GumbelSample gumbel_softmax(const torch::Tensor& logits, double tau, at::Generator& generator) {
  const auto g = -torch::log(-torch::log(uniform_like(logits, generator)));
  GumbelSample s;
  s.soft = torch::softmax((logits + g) / tau, 1);
  const auto index = s.soft.argmax(1, true);
  const auto one_hot = torch::zeros_like(s.soft).scatter_(1, index, 1.0);
  s.hard = one_hot - s.soft.detach() + s.soft;
  return s;
}

GumbelSample binary_gumbel(const torch::Tensor& logits, double tau, at::Generator& generator) {
  const auto u = uniform_like(logits, generator);
  GumbelSample s;
  s.soft = torch::sigmoid((logits + torch::log(u) - torch::log(1.0 - u)) / tau);
  const auto on = (s.soft > 0.5).to(s.soft.dtype());
  s.hard = on - s.soft.detach() + s.soft;
  return s;
}

torch::Tensor usage_cv_squared(const torch::Tensor& probabilities) {
  const auto usage = probabilities.sum(0);
  const auto mean = usage.mean();
  return ((usage - mean) * (usage - mean)).mean() / (mean * mean + 1e-10);
}

}  // namespace uno::train
