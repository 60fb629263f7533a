#include <chrono>
#include <cstdio>

#include <gtest/gtest.h>

#include "cli/perturbation.hpp"
#include "frontend/frame_quality.hpp"
#include "frontend/image_pyramid.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;
constexpr int kLevels = 4;

class FrameQualityTest : public ::testing::Test {
 protected:
  void SetUp() override { ASSERT_TRUE(pyramid_.configure(kWidth, kHeight, kLevels).ok()); }
  FrameQuality measure(const Image& image) {
    pyramid_.build(image.view());
    return measure_frame_quality(pyramid_);
  }
  // A gate that has seen `frames` sharp frames of the moving texture.
  FrameQualityGate seasoned_gate(int frames = 4) {
    FrameQualityGate gate;
    for (int k = 0; k < frames; ++k) {
      const FrameQuality q = measure(texture_.render(kWidth, kHeight, 2.0 * k, k));
      EXPECT_EQ(gate.judge(q), FrameVerdict::kUsable) << "frame " << k;
      gate.accept(q);
    }
    return gate;
  }
  Image frame() const { return texture_.render(kWidth, kHeight, 9.0, 4.0); }

  test::SmoothTexture texture_{7};
  ImagePyramid pyramid_;
};

TEST_F(FrameQualityTest, AMovedSharpFrameIsUsable) {
  const FrameQualityGate gate = seasoned_gate();
  EXPECT_EQ(gate.judge(measure(frame())), FrameVerdict::kUsable);
}

TEST_F(FrameQualityTest, BlackAndFlatFramesAreUnusable) {
  const FrameQualityGate gate = seasoned_gate();
  Image black = frame();
  perturb::fill_black(black);
  EXPECT_EQ(gate.judge(measure(black)), FrameVerdict::kUnusable);
  // Even without a reference: nothing to track.
  EXPECT_EQ(FrameQualityGate().judge(measure(black)), FrameVerdict::kUnusable);
  Image flat = frame();
  perturb::flatten(flat, perturb::scaled_to_width(21, kWidth), 20);
  EXPECT_EQ(gate.judge(measure(flat)), FrameVerdict::kUnusable);
}

// A frame of pure noise (sensor interference) has more fine detail than
// any scene: unusable, so it neither gets tracked nor drags the reference
// up until the real frames after it look blurred.
TEST_F(FrameQualityTest, AFrameOfPureNoiseIsUnusable) {
  FrameQualityGate gate = seasoned_gate();
  Image noise = frame();
  perturb::fill_static(noise, 3);
  EXPECT_EQ(gate.judge_next(measure(noise)), FrameVerdict::kUnusable);
  EXPECT_EQ(gate.judge_next(measure(frame())), FrameVerdict::kUsable);
}

// A reference no frame matches any more (here: one taken from noise, as
// on the first frame after a reset) is given up after kReanchorFrames
// unusable frames in a row; a black stretch never re-anchors the gate.
TEST_F(FrameQualityTest, AReferenceNoFrameMatchesIsGivenUp) {
  FrameQualityGate gate;
  Image noise = frame();
  perturb::fill_static(noise, 3);
  ASSERT_EQ(gate.judge_next(measure(noise)), FrameVerdict::kUsable);
  gate.accept(measure(noise));
  const FrameQuality scene = measure(frame());
  for (int k = 0; k < kReanchorFrames; ++k) EXPECT_EQ(gate.judge_next(scene), FrameVerdict::kUnusable) << k;
  EXPECT_EQ(gate.judge_next(scene), FrameVerdict::kUsable);
  gate.accept(scene);
  Image black = frame();
  perturb::fill_black(black);
  const FrameQuality dark = measure(black);
  for (int k = 0; k < 2 * kReanchorFrames; ++k) EXPECT_EQ(gate.judge_next(dark), FrameVerdict::kUnusable) << k;
  EXPECT_EQ(gate.judge_next(scene), FrameVerdict::kUsable);
}

TEST_F(FrameQualityTest, ABlurredFrameIsUnusableAgainstSharpOnes) {
  const FrameQualityGate gate = seasoned_gate();
  Image blurred = frame();
  perturb::gaussian_blur(blurred, 2.0);
  const FrameQuality q = measure(blurred);
  EXPECT_EQ(gate.judge(q), FrameVerdict::kUnusable);
  // The same blur on every frame is the camera, not a bad frame.
  FrameQualityGate blurred_gate;
  blurred_gate.accept(q);
  Image next = texture_.render(kWidth, kHeight, 11.0, 5.0);
  perturb::gaussian_blur(next, 2.0);
  EXPECT_EQ(blurred_gate.judge(measure(next)), FrameVerdict::kUsable);
}

TEST_F(FrameQualityTest, HalfTheExposureIsAJumpWhoseMapRestoresTheReference) {
  const FrameQualityGate gate = seasoned_gate();
  const FrameQuality sharp = measure(frame());
  Image dark = frame();
  perturb::apply_gain(dark, 500);
  const FrameQuality q = measure(dark);
  ASSERT_EQ(gate.judge(q), FrameVerdict::kExposureJump);
  std::int32_t gain_q8 = 0, bias = 0;
  gate.exposure_map(q, &gain_q8, &bias);
  EXPECT_NEAR(gain_q8, 512, 40);
  EXPECT_NEAR((gain_q8 * q.mean_grey) / 256 + bias, sharp.mean_grey, 3);
  // A x0.8 change is within the usual drift of auto exposure.
  Image dimmer = frame();
  perturb::apply_gain(dimmer, 800);
  EXPECT_EQ(gate.judge(measure(dimmer)), FrameVerdict::kUsable);
}

// Not a bound (timing on a shared machine is noisy): the cost, printed.
TEST_F(FrameQualityTest, PrintsItsCost) {
  const Image image = frame();
  pyramid_.build(image.view());
  constexpr int kRepeats = 200;
  std::int64_t sum = 0;
  const auto start = std::chrono::steady_clock::now();
  for (int k = 0; k < kRepeats; ++k) sum += measure_frame_quality(pyramid_).texture_q4;
  const auto ns =
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - start).count();
  std::printf("[ frame quality 640x480 ] %.3f ms per frame (checksum %lld)\n",
              1e-6 * static_cast<double>(ns) / kRepeats, static_cast<long long>(sum));
  EXPECT_GT(sum, 0);
}

}  // namespace
}  // namespace uno
