// After configure(), estimate() must not touch the heap: every malloc-family
// call of the test binary is counted (support/malloc_counter; operator new
// ends in malloc too). Skipped under sanitizers, which own malloc.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/geometric_expert.hpp"
#include "geometry_scene.hpp"
#include "support/malloc_counter.hpp"

namespace uno {
namespace {

TEST(GeometryAllocation, EstimateDoesNotAllocateAfterConfigure) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  test::SceneSpec general;
  general.outlier_fraction = 0.3;
  general.noise_px = 0.5;
  general.R_cur_ref = so3_exp(Vec3(0.02, -0.06, 0.01));
  general.t_cur_ref = Vec3(0.6, 0.05, 0.1);
  test::SceneSpec rotation = general;
  rotation.t_cur_ref = Vec3::Zero();
  test::SceneSpec planar = general;
  planar.planar = true;
  planar.plane_normal_ref = Vec3(0.3, -0.2, 1.0).normalized();
  // Every branch: essential, rotation only, homography, failure.
  const test::Scene scenes[] = {test::make_scene(general), test::make_scene(rotation), test::make_scene(planar)};
  std::vector<Vec2> noise(300);
  test::SceneRng rng(5);
  for (auto& p : noise) p = rng.uniform2(-0.6, 0.6);

  GeometricExpert expert;
  ASSERT_TRUE(expert.configure(kMaxGeometryPoints, RelativePoseParams{}).ok());
  std::vector<std::uint8_t> mask(kMaxGeometryPoints);
  RelativePoseModel models[4];
  const std::uint64_t calls_before = support::malloc_count();
  support::set_malloc_counting(true);
  for (int k = 0; k < 3; ++k) models[k] = expert.estimate(scenes[k].xy_ref, scenes[k].xy_cur, 1, mask).model;
  models[3] = expert.estimate(noise, scenes[0].xy_cur, 1, mask).model;
  support::set_malloc_counting(false);
  EXPECT_EQ(support::malloc_count() - calls_before, 0u);
  // The four calls did take the four branches.
  EXPECT_EQ(models[0], RelativePoseModel::kEssential);
  EXPECT_EQ(models[1], RelativePoseModel::kRotationOnly);
  EXPECT_EQ(models[2], RelativePoseModel::kHomography);
  EXPECT_EQ(models[3], RelativePoseModel::kFailed);
}

}  // namespace
}  // namespace uno
