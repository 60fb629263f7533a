// WindowBundle with depth-prior samples: landmarks hosted by a keyframe with
// an affine map get prior residuals, the hosts' (A, B) are refined and
// written back, and an exact prior brings noisy structure closer to truth.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "core/prng.hpp"
#include "vo/window_bundle.hpp"
#include "support/random_draws.hpp"

namespace uno {
namespace {

constexpr int kKeyframes = 4;
constexpr int kLandmarks = 80;
constexpr double kBaselineM = 0.3;          // keyframe k sits at x = k * kBaselineM, looking down +z
constexpr double kPixelNoiseNorm = 0.002;   // 1 px at fx = 500
constexpr double kDepthNoiseRel = 0.03;     // initial landmark depths are off by up to this
constexpr double kPriorScale = 0.37;        // prior = kPriorScale * depth_m + kPriorShift
constexpr double kPriorShift = 1.2;

struct Scene {
  std::array<Vec3, kLandmarks> p_world{};
  KeyframeWindow window;
  TrackSet tracks;
};

// Observations carry up to 1 px of noise (keyframe 0's bearings, the
// anchors, are exact); with_prior: samples of an exact prior in every
// keyframe, whose affine map starts 3 % off.
void build(Scene* scene, bool with_prior) {
  Prng prng(11);
  for (Vec3& p : scene->p_world) {
    p = test::uniform_vec3(prng, Vec3(-3.0, -2.0, 4.0), Vec3(3.0, 2.0, 12.0));
  }
  scene->window.configure(kLandmarks, with_prior);
  scene->tracks.configure(kLandmarks);
  std::array<std::uint32_t, kLandmarks> ids{};
  std::array<Vec2, kLandmarks> xy{};
  std::array<float, kLandmarks> samples{};
  for (int k = 0; k < kKeyframes; ++k) {
    WindowKeyframe keyframe;
    keyframe.frame_index = static_cast<std::uint64_t>(10 * k);
    keyframe.T_world_cam = SE3(Mat3::Identity(), Vec3(kBaselineM * k, 0.0, 0.0));
    keyframe.has_affine = with_prior;
    keyframe.affine_scale = 1.03 / kPriorScale;
    keyframe.affine_shift_m = -kPriorShift / kPriorScale;
    keyframe.prior_sigma_rel = 0.02;
    const SE3 T_cam_world = keyframe.T_world_cam.inverse();
    for (int l = 0; l < kLandmarks; ++l) {
      const Vec3 p_cam = T_cam_world * scene->p_world[static_cast<std::size_t>(l)];
      const Vec2 noise = kPixelNoiseNorm * test::uniform_vec2(prng, -1.0, 1.0);
      ids[static_cast<std::size_t>(l)] = static_cast<std::uint32_t>(l);
      xy[static_cast<std::size_t>(l)] = p_cam.head<2>() / p_cam.z() + (k == 0 ? Vec2::Zero() : noise);
      samples[static_cast<std::size_t>(l)] = static_cast<float>(kPriorScale * p_cam.z() + kPriorShift);
    }
    scene->window.push(keyframe, ids, xy, with_prior ? std::span<const float>(samples) : std::span<const float>());
  }
  for (int l = 0; l < kLandmarks; ++l) {
    TrackOrigin origin;
    scene->tracks.add(static_cast<std::uint32_t>(l), Vec2f::Zero(), xy[static_cast<std::size_t>(l)], origin);
    const double error = 1.0 + kDepthNoiseRel * (2.0 * prng.uniform01() - 1.0);
    scene->tracks.set_point(l, scene->p_world[static_cast<std::size_t>(l)] * error, 5.0);
  }
}

double depth_rmse_m(const Scene& scene) {
  double sum = 0.0;
  for (int l = 0; l < kLandmarks; ++l) sum += (scene.tracks.p_world(l) - scene.p_world[static_cast<std::size_t>(l)]).squaredNorm();
  return std::sqrt(sum / kLandmarks);
}

TEST(WindowBundlePrior, ExactPriorRefinesAffineMapAndImprovesStructure) {
  WindowBundleOptions options;
  options.adjuster.huber_delta_norm = kPixelNoiseNorm;
  options.pixel_sigma_norm = kPixelNoiseNorm;
  options.prior_weight = 1.0;
  double rmse[2] = {0.0, 0.0};
  for (int with_prior = 0; with_prior < 2; ++with_prior) {
    Scene scene;
    build(&scene, with_prior == 1);
    WindowBundle bundle;
    bundle.configure(options);
    const WindowBundleReport report = bundle.optimise(scene.window, scene.tracks);
    ASSERT_TRUE(report.solved);
    EXPECT_EQ(report.landmarks, kLandmarks);
    rmse[with_prior] = depth_rmse_m(scene);
    if (with_prior == 0) {
      EXPECT_EQ(report.priors, 0);
      EXPECT_EQ(scene.window.record(0).affine_scale, 1.03 / kPriorScale) << "no prior: the map is left alone";
      continue;
    }
    // Every landmark is hosted by keyframe 0, which has samples; those whose
    // initial depth error plus the map's 3 % exceed the 3-sigma gate (6 %) stay out.
    EXPECT_GT(report.priors, kLandmarks / 2);
    EXPECT_LT(report.priors, kLandmarks);
    // The host's scale moved from 3 % off towards the truth; the others host nothing.
    const double scale_error = std::abs(scene.window.record(0).affine_scale * kPriorScale - 1.0);
    EXPECT_LT(scale_error, 0.01) << scene.window.record(0).affine_scale;
    EXPECT_EQ(scene.window.record(1).affine_scale, 1.03 / kPriorScale);
  }
  std::printf("[ window bundle ] landmark rmse without prior %.4f m, with exact prior %.4f m\n", rmse[0], rmse[1]);
  EXPECT_LT(rmse[1], 0.8 * rmse[0]);
}

// Samples that the current structure contradicts by more than the gate are
// left out: the prior residual is not robust.
TEST(WindowBundlePrior, SamplesBeyondTheGateAreLeftOut) {
  Scene scene;
  build(&scene, true);
  for (int k = 0; k < kKeyframes; ++k) scene.window.record(k).affine_scale = 1.5 / kPriorScale;  // 50 % off
  WindowBundleOptions options;
  options.adjuster.huber_delta_norm = kPixelNoiseNorm;
  WindowBundle bundle;
  bundle.configure(options);
  const WindowBundleReport report = bundle.optimise(scene.window, scene.tracks);
  EXPECT_EQ(report.priors, 0);
}

}  // namespace
}  // namespace uno
