// The loss library against values worked out by hand from the definitions
// in ../shared/design/UNO.md (SSIM, 0.85 / 0.15 photometric, normalised
// depth difference).
#include <array>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "loss/geometric_error.hpp"
#include "loss/photometric_error.hpp"
#include "loss/photometric_map.hpp"
#include "loss/ssim.hpp"

namespace uno::loss {
namespace {

constexpr double kC1 = 1e-4;
constexpr double kC2 = 9e-4;

TEST(Ssim, IdenticalWindowsAreOne) {
  const std::array<double, 4> x{0.1, 0.7, 0.3, 0.9};
  EXPECT_DOUBLE_EQ(window_ssim<double>(x, x), 1.0);
}

TEST(Ssim, FlatWindowsKeepOnlyTheLuminanceTerm) {
  const std::array<double, 3> x{0.5, 0.5, 0.5};
  const std::array<double, 3> y{0.25, 0.25, 0.25};
  // No variance: the contrast-structure factor is c2 / c2.
  EXPECT_DOUBLE_EQ(window_ssim<double>(x, y), (0.25 + kC1) / (0.3125 + kC1));
}

TEST(Ssim, InvertedPairIsNearMinusOne) {
  const std::array<double, 2> x{0.0, 1.0};
  const std::array<double, 2> y{1.0, 0.0};
  // Means 0.5, variances 0.25, covariance -0.25.
  EXPECT_DOUBLE_EQ(window_ssim<double>(x, y), (kC2 - 0.5) / (kC2 + 0.5));
}

TEST(Ssim, FloatAgreesWithDouble) {
  const std::array<double, 9> xd{0.1, 0.2, 0.8, 0.4, 0.5, 0.6, 0.9, 0.05, 0.33};
  const std::array<double, 9> yd{0.12, 0.25, 0.7, 0.41, 0.45, 0.66, 0.8, 0.1, 0.3};
  std::array<float, 9> xf{}, yf{};
  for (int i = 0; i < 9; ++i) {
    xf[i] = static_cast<float>(xd[i]);
    yf[i] = static_cast<float>(yd[i]);
  }
  EXPECT_NEAR(window_ssim<float>(xf, yf), window_ssim<double>(xd, yd), 1e-6);
}

TEST(Photometric, WeightsAreThePapers) {
  EXPECT_DOUBLE_EQ(photometric_error(1.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(photometric_error(-1.0, 0.0), 0.85);
  EXPECT_DOUBLE_EQ(photometric_error(1.0, 1.0), 0.15);
  EXPECT_DOUBLE_EQ(photometric_error(0.0, 0.2), 0.85 * 0.5 + 0.15 * 0.2);
}

TEST(Photometric, DissimilarityIsClamped) {
  EXPECT_DOUBLE_EQ(ssim_dissimilarity(1.0 + 1e-9), 0.0);
  EXPECT_DOUBLE_EQ(ssim_dissimilarity(-1.0 - 1e-9), 1.0);
}

TEST(Photometric, WindowErrorCombinesSsimAndMeanL1) {
  const std::array<double, 2> x{0.0, 1.0};
  const std::array<double, 2> y{1.0, 0.0};
  const double ssim = (kC2 - 0.5) / (kC2 + 0.5);
  EXPECT_DOUBLE_EQ(window_photometric_error<double>(x, y), 0.85 * (1.0 - ssim) / 2.0 + 0.15 * 1.0);
}

TEST(Geometric, NormalisedDifference) {
  EXPECT_DOUBLE_EQ(geometric_error(2.0, 1.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(geometric_error(1.0, 2.0), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(geometric_error(5.0, 5.0), 0.0);
  // Scale-free: a monocular depth has no unit.
  EXPECT_DOUBLE_EQ(geometric_error(20.0, 10.0), geometric_error(2.0, 1.0));
  EXPECT_DOUBLE_EQ(kGeometricWeight / kPhotometricWeight, 0.1);
}

TEST(PhotometricMap, ReflectsAboutTheBorderPixel) {
  EXPECT_EQ(reflect_index(-1, 5), 1);
  EXPECT_EQ(reflect_index(5, 5), 3);
  EXPECT_EQ(reflect_index(2, 5), 2);
}

TEST(PhotometricMap, CornerPixelUsesTheReflectedWindow) {
  // 2x2 images: the window at (0, 0) reflects to rows/columns {1, 0, 1}.
  const std::array<float, 4> a{0.0f, 1.0f, 1.0f, 0.0f};
  const std::array<float, 4> b{0.5f, 0.5f, 0.5f, 0.5f};
  const FloatImageView va{a.data(), 2, 2, 2};
  const FloatImageView vb{b.data(), 2, 2, 2};
  std::vector<float> out(4);
  photometric_error_map(va, vb, out);
  // Window of a at (0,0): rows 1,0,1 x cols 1,0,1 ->
  // a(1,1) a(0,1) a(1,1) / a(1,0) a(0,0) a(1,0) / a(1,1) a(0,1) a(1,1) = 0 1 0 / 1 0 1 / 0 1 0.
  const std::array<double, 9> wa{0, 1, 0, 1, 0, 1, 0, 1, 0};
  const std::array<double, 9> wb{0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5, 0.5};
  const double expected = photometric_error(window_ssim<double>(wa, wb), 0.5);
  EXPECT_NEAR(out[0], expected, 1e-6);
}

TEST(PhotometricMap, IdenticalImagesHaveNoError) {
  std::vector<float> a(6 * 4);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = static_cast<float>((i * 37) % 11) / 10.0f;
  const FloatImageView v{a.data(), 6, 4, 6};
  std::vector<float> out(a.size(), -1.0f);
  photometric_error_map(v, v, out);
  for (float e : out) EXPECT_NEAR(e, 0.0f, 1e-6f);
}

}  // namespace
}  // namespace uno::loss
