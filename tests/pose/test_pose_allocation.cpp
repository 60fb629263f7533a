// After configure(), solve() and refine() must not touch the heap: every
// malloc in the test binary is counted while a solve runs. (glibc lets a
// program interpose malloc; sanitizer runtimes own malloc themselves, so the
// check is skipped under them.)
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include <gtest/gtest.h>

#include "pose/pnp.hpp"
#include "pose/reprojection_jacobian.hpp"
#include "pose/triangulation.hpp"
#include "pose_scene.hpp"
#include "support/malloc_counter.hpp"

namespace uno {
namespace {

TEST(PoseAllocation, SolveRefineAndTriangulateDoNotAllocate) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  const test::PnpScene scene = test::make_scene(8, {.n_points = 300, .noise_px = 0.5, .outlier_ratio = 0.3});
  PnpSolver solver;
  ASSERT_TRUE(solver.configure(kMaxPnpPoints, {.inlier_threshold_norm = 0.003}).ok());
  std::vector<std::uint8_t> mask(scene.p_world.size());
  const SE3 T_init = SE3::exp((Vec6() << 0.05, 0.0, 0.02, 0.0, 0.03, 0.0).finished()) * scene.T_cam_world;
  const SE3 views[2] = {scene.T_cam_world, SE3(Mat3::Identity(), Vec3(-0.5, 0, 0)) * scene.T_cam_world};
  const Vec2 obs[2] = {project_normalized(views[0] * scene.p_world[0]), project_normalized(views[1] * scene.p_world[0])};

  const std::uint64_t calls_before = support::malloc_count();
  support::set_malloc_counting(true);
  const PnpResult solved = solver.solve(scene.p_world, scene.xy, 3, mask);
  const PnpResult refined = solver.refine(scene.p_world, scene.xy, T_init, mask);
  const Triangulated two_view = triangulate_two_view(views[1] * views[0].inverse(), obs[0], obs[1]);
  Vec3 p_world;
  const bool multi_view = triangulate_multi_view(views, obs, &p_world);
  support::set_malloc_counting(false);
  const std::uint64_t calls_solving = support::malloc_count() - calls_before;

  EXPECT_TRUE(solved.ok && refined.ok && two_view.valid && multi_view);
  EXPECT_EQ(calls_solving, 0u);
}

}  // namespace
}  // namespace uno
