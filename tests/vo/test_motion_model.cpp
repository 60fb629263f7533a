#include <gtest/gtest.h>

#include "vo/motion_model.hpp"

namespace uno {
namespace {

SE3 pose(const Vec3& rotation_vector, const Vec3& t_m) { return SE3(so3_exp(rotation_vector), t_m); }

void expect_near(const SE3& a, const SE3& b) {
  EXPECT_LT((a.rotation() - b.rotation()).norm(), 1e-12);
  EXPECT_LT((a.translation() - b.translation()).norm(), 1e-12);
}

TEST(MotionModel, RepeatsTheLastStep) {
  MotionModel motion;
  motion.reset(pose(Vec3::Zero(), Vec3(0, 0, 0)), pose(Vec3::Zero(), Vec3(1, 0, 0)), 1);
  expect_near(motion.predict(), pose(Vec3::Zero(), Vec3(2, 0, 0)));
  EXPECT_EQ(motion.last_step_m(), Vec3(1, 0, 0));

  // With a turn, the step is repeated in the camera's own frame.
  const SE3 A = pose(Vec3(0, 0.1, 0), Vec3(0.5, 0, 1));
  const SE3 B = pose(Vec3(0.02, 0.15, 0), Vec3(0.7, 0.1, 1.4));
  motion.reset(A, B, 7);
  expect_near(motion.predict(), B * (A.inverse() * B));
  EXPECT_EQ(motion.last_index(), 7u);
  const SE3 C = motion.predict();
  motion.advance(C, 8);
  expect_near(motion.predict(), C * (B.inverse() * C));
}

TEST(MotionModel, WithoutVelocityPredictsTheLastPose) {
  MotionModel motion;
  expect_near(motion.predict(), SE3());
  EXPECT_EQ(motion.last_step_m(), Vec3::Zero());
  const SE3 B = pose(Vec3(0.02, 0.15, 0), Vec3(0.7, 0.1, 1.4));
  motion.reset(SE3(), B, 3);
  motion.drop_velocity();
  EXPECT_FALSE(motion.has_velocity());
  expect_near(motion.predict(), B);
  EXPECT_EQ(motion.last_step_m(), Vec3::Zero());
}

// A refined last pose (a collected window solve) moves the prediction with
// it; the velocity, a relative motion, stays.
TEST(MotionModel, CorrectingTheLastPoseKeepsTheVelocity) {
  const SE3 A = pose(Vec3(0, 0.1, 0), Vec3(0.5, 0, 1));
  const SE3 B = pose(Vec3(0.02, 0.15, 0), Vec3(0.7, 0.1, 1.4));
  const SE3 B_refined = pose(Vec3(0.021, 0.149, 0), Vec3(0.71, 0.1, 1.39));
  MotionModel motion;
  motion.reset(A, B, 1);
  motion.correct_last(B_refined);
  expect_near(motion.last(), B_refined);
  expect_near(motion.predict(), B_refined * (A.inverse() * B));
}

}  // namespace
}  // namespace uno
