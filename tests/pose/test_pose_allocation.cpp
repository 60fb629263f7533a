// After configure(), solve() and refine() must not touch the heap: every
// malloc in the test binary is counted while a solve runs. (glibc lets a
// program interpose malloc; sanitizer runtimes own malloc themselves, so the
// check is skipped under them.)
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "pose/pnp.hpp"
#include "pose/reprojection_jacobian.hpp"
#include "pose/triangulation.hpp"
#include "pose_scene.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define UNO_POSE_COUNT_MALLOC 0
#else
#define UNO_POSE_COUNT_MALLOC 1
#endif

#if UNO_POSE_COUNT_MALLOC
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
}
#endif

namespace uno {
namespace {

TEST(PoseAllocation, SolveRefineAndTriangulateDoNotAllocate) {
#if !UNO_POSE_COUNT_MALLOC
  GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
#else
  const test::PnpScene scene = test::make_scene(8, {.n_points = 300, .noise_px = 0.5, .outlier_ratio = 0.3});
  PnpSolver solver;
  ASSERT_TRUE(solver.configure(kMaxPnpPoints, {.inlier_threshold_norm = 0.003}).ok());
  std::vector<std::uint8_t> mask(scene.p_world.size());
  const SE3 T_init = SE3::exp((Vec6() << 0.05, 0.0, 0.02, 0.0, 0.03, 0.0).finished()) * scene.T_cam_world;
  const SE3 views[2] = {scene.T_cam_world, SE3(Mat3::Identity(), Vec3(-0.5, 0, 0)) * scene.T_cam_world};
  const Vec2 obs[2] = {project_normalized(views[0] * scene.p_world[0]), project_normalized(views[1] * scene.p_world[0])};

  g_heap_calls = 0;
  g_counting = true;
  const PnpResult solved = solver.solve(scene.p_world, scene.xy, 3, mask);
  const PnpResult refined = solver.refine(scene.p_world, scene.xy, T_init, mask);
  const Triangulated two_view = triangulate_two_view(views[1] * views[0].inverse(), obs[0], obs[1]);
  Vec3 p_world;
  const bool multi_view = triangulate_multi_view(views, obs, &p_world);
  g_counting = false;

  EXPECT_TRUE(solved.ok && refined.ok && two_view.valid && multi_view);
  EXPECT_EQ(g_heap_calls.load(), 0);
  // The counter itself works: an allocation is seen (volatile: not elided).
  g_counting = true;
  void* volatile probe = std::malloc(64);
  g_counting = false;
  std::free(probe);
  EXPECT_GT(g_heap_calls.load(), 0);
#endif
}

}  // namespace
}  // namespace uno
