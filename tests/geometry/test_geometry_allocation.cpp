// After configure(), estimate() must not touch the heap: every malloc of
// the test binary is counted while it runs (operator new ends in malloc
// too). glibc lets a program interpose malloc; sanitizer runtimes own it,
// so the check is skipped under them.
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "geometry/geometric_expert.hpp"
#include "geometry_scene.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define UNO_GEOMETRY_COUNT_MALLOC 0
#else
#define UNO_GEOMETRY_COUNT_MALLOC 1
#endif

#if UNO_GEOMETRY_COUNT_MALLOC
namespace {
std::atomic<long> g_heap_calls{0};
std::atomic<bool> g_counting{false};
void note_heap_call() {
  if (g_counting.load(std::memory_order_relaxed)) g_heap_calls.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void* malloc(std::size_t size) {
  note_heap_call();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_heap_call();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_heap_call();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note_heap_call();
  return __libc_memalign(alignment, size);
}
}
#endif

namespace uno {
namespace {

TEST(GeometryAllocation, EstimateDoesNotAllocateAfterConfigure) {
#if !UNO_GEOMETRY_COUNT_MALLOC
  GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
#else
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
  for (auto& p : noise) p = Vec2(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6));

  GeometricExpert expert;
  ASSERT_TRUE(expert.configure(kMaxGeometryPoints, RelativePoseParams{}).ok());
  std::vector<std::uint8_t> mask(kMaxGeometryPoints);
  RelativePoseModel models[4];
  g_heap_calls = 0;
  g_counting = true;
  for (int k = 0; k < 3; ++k) models[k] = expert.estimate(scenes[k].xy_ref, scenes[k].xy_cur, 1, mask).model;
  models[3] = expert.estimate(noise, scenes[0].xy_cur, 1, mask).model;
  g_counting = false;
  EXPECT_EQ(g_heap_calls.load(), 0);
  // The four calls did take the four branches.
  EXPECT_EQ(models[0], RelativePoseModel::kEssential);
  EXPECT_EQ(models[1], RelativePoseModel::kRotationOnly);
  EXPECT_EQ(models[2], RelativePoseModel::kHomography);
  EXPECT_EQ(models[3], RelativePoseModel::kFailed);
#endif
}

}  // namespace
}  // namespace uno
