// Training's torch losses against the loss library the back-end uses
// (src/loss): same inputs, the same per-pixel values to float tolerance.
#include <vector>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "loss/geometric_error.hpp"
#include "loss/photometric_map.hpp"
#include "train/torch_losses.hpp"

namespace uno::train {
namespace {

constexpr int kWidth = 11;
constexpr int kHeight = 7;

std::vector<float> to_vector(const torch::Tensor& t) {
  const auto c = t.contiguous();
  return std::vector<float>(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
}

TEST(TorchLosses, PhotometricMapMatchesTheLossLibrary) {
  torch::manual_seed(7);
  const auto a = torch::rand({1, 1, kHeight, kWidth});
  const auto b = torch::clamp(a + 0.2 * torch::randn({1, 1, kHeight, kWidth}), 0, 1);
  const auto ta = to_vector(a);
  const auto tb = to_vector(b);
  std::vector<float> expected(ta.size());
  loss::photometric_error_map({ta.data(), kWidth, kHeight, kWidth}, {tb.data(), kWidth, kHeight, kWidth}, expected);
  const auto got = to_vector(photometric_error_map(a, b));
  ASSERT_EQ(got.size(), expected.size());
  double worst = 0;
  for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, double(std::abs(got[i] - expected[i])));
  EXPECT_LT(worst, 2e-5);
  // Not trivially equal: the images differ, so the error is not zero.
  EXPECT_GT(photometric_error_map(a, b).mean().item<float>(), 0.01f);
}

TEST(TorchLosses, GeometricErrorMatchesTheLossLibrary) {
  const auto warped = torch::tensor({2.0f, 1.0f, 5.0f, 0.5f});
  const auto target = torch::tensor({1.0f, 2.0f, 5.0f, 4.0f});
  const auto got = to_vector(geometric_error_map(warped, target));
  const float w[] = {2.0f, 1.0f, 5.0f, 0.5f};
  const float t[] = {1.0f, 2.0f, 5.0f, 4.0f};
  for (int i = 0; i < 4; ++i) EXPECT_FLOAT_EQ(got[i], loss::geometric_error(w[i], t[i]));
}

TEST(TorchLosses, SmoothnessIsZeroForFlatDisparityAndPositiveOtherwise) {
  const auto image = torch::rand({1, 1, kHeight, kWidth});
  EXPECT_FLOAT_EQ(edge_aware_smoothness(torch::ones({1, 1, kHeight, kWidth}), image).item<float>(), 0.0f);
  EXPECT_GT(edge_aware_smoothness(torch::rand({1, 1, kHeight, kWidth}) + 0.1, image).item<float>(), 0.0f);
}

}  // namespace
}  // namespace uno::train
