#include <memory>

#include <gtest/gtest.h>

#include "backend/bundle_problem.hpp"

namespace uno {
namespace {

TEST(BundleProblem, CapacitiesAndIndicesAreChecked) {
  auto problem = std::make_unique<BundleProblem>();
  for (int k = 0; k < kMaxWindowKeyframes; ++k) {
    const Result<int> r = problem->add_keyframe({});
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(*r, k);
  }
  const Result<int> full = problem->add_keyframe({});
  ASSERT_FALSE(full.ok());
  EXPECT_EQ(full.error().code, ErrorCode::kRuntime);

  EXPECT_FALSE(problem->add_landmark({.host_keyframe = kMaxWindowKeyframes, .inv_depth_per_m = 0.2}).ok());
  EXPECT_FALSE(problem->add_landmark({.host_keyframe = 0, .inv_depth_per_m = -0.2}).ok());
  for (int l = 0; l < kMaxWindowLandmarks; ++l)
    ASSERT_TRUE(problem->add_landmark({.host_keyframe = 0, .inv_depth_per_m = 0.2}).ok());
  EXPECT_EQ(problem->add_landmark({.host_keyframe = 0, .inv_depth_per_m = 0.2}).error().code, ErrorCode::kRuntime);

  EXPECT_EQ(problem->add_observation(0, 0, Vec2::Zero()).error().code, ErrorCode::kUsage);  // host
  EXPECT_FALSE(problem->add_observation(kMaxWindowLandmarks, 1, Vec2::Zero()).ok());
  for (int o = 0; o < kMaxWindowObservations; ++o) ASSERT_TRUE(problem->add_observation(o % kMaxWindowLandmarks, 1, Vec2::Zero()).ok());
  EXPECT_EQ(problem->add_observation(0, 1, Vec2::Zero()).error().code, ErrorCode::kRuntime);

  problem->clear();
  EXPECT_EQ(problem->num_keyframes(), 0);
  EXPECT_EQ(problem->num_landmarks(), 0);
  EXPECT_EQ(problem->num_observations(), 0);
  EXPECT_TRUE(problem->add_keyframe({}).ok());
}

TEST(BundleProblem, LandmarkPointFromHostBearingAndInverseDepth) {
  BundleProblem problem;
  const SE3 T_world_cam(so3_exp(Vec3(0.1, -0.2, 0.3)), Vec3(1.0, 2.0, 3.0));
  ASSERT_TRUE(problem.add_keyframe({.T_cam_world = T_world_cam.inverse()}).ok());
  ASSERT_TRUE(problem.add_landmark({.host_keyframe = 0, .xy_host = Vec2(0.1, -0.2), .inv_depth_per_m = 0.25}).ok());
  const Vec3 expected = T_world_cam * Vec3(0.4, -0.8, 4.0);
  EXPECT_LE((problem.landmark_point_world(0) - expected).norm(), 1e-12);
}

}  // namespace
}  // namespace uno
