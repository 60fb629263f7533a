// Properties of the three motion profiles, read off their ground truth.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "synthetic/det_math.hpp"
#include "synthetic/motion.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::synthetic {
namespace {

constexpr double kRadToDeg = 180.0 / kPi;

Trajectory default_gt(MotionProfile p) { return make_groundtruth(p, default_frame_count(p)); }

double dt_s(MotionProfile p) { return 1.0 / frame_rate_hz(p); }

// Angular velocity in the camera frame between consecutive frames, deg/s.
Vec3 body_rate_deg_s(const StampedPose& a, const StampedPose& b, double dt) {
  const Mat3 R_rel = a.T_world_cam.rotation().transpose() * b.T_world_cam.rotation();
  return so3_log(R_rel) * (kRadToDeg / dt);
}

double speed_m_s(const StampedPose& a, const StampedPose& b, double dt) {
  return (b.T_world_cam.translation() - a.T_world_cam.translation()).norm() / dt;
}

TEST(MotionProfiles, DefaultLengthsRatesAndStamps) {
  EXPECT_EQ(default_frame_count(MotionProfile::kCar), 120);
  EXPECT_EQ(default_frame_count(MotionProfile::kDrone), 150);
  EXPECT_EQ(default_frame_count(MotionProfile::kHandheld), 150);
  EXPECT_EQ(frame_rate_hz(MotionProfile::kCar), 10);
  EXPECT_EQ(frame_rate_hz(MotionProfile::kDrone), 20);
  EXPECT_EQ(frame_rate_hz(MotionProfile::kHandheld), 30);
  const Trajectory car = default_gt(MotionProfile::kCar);
  ASSERT_EQ(car.size(), 120u);
  EXPECT_EQ(car[0].t_ns, 0);
  EXPECT_EQ(car[1].t_ns, 100'000'000);
  EXPECT_EQ(car[119].t_ns, 11'900'000'000);
  const Trajectory handheld = default_gt(MotionProfile::kHandheld);
  EXPECT_EQ(handheld[1].t_ns, 33'333'333);
  EXPECT_EQ(handheld[3].t_ns, 100'000'000);
  EXPECT_EQ(frame_time_ns(MotionProfile::kDrone, 7), 350'000'000);
}

TEST(MotionProfiles, PosesAreProperRigidTransforms) {
  for (MotionProfile p :
       {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld, MotionProfile::kRotation}) {
    for (const StampedPose& s : default_gt(p)) {
      const Mat3& R = s.T_world_cam.rotation();
      ASSERT_TRUE((R.transpose() * R).isIdentity(1e-12)) << to_string(p);
      ASSERT_NEAR(R.determinant(), 1.0, 1e-12);
    }
  }
}

// The pure-rotation profile: the position is the origin bit for bit, the
// camera turns about every axis at rates up to a few tens of deg/s.
TEST(MotionProfiles, RotationTurnsOnTheSpot) {
  const Trajectory gt = default_gt(MotionProfile::kRotation);
  ASSERT_EQ(gt.size(), 150u);
  EXPECT_EQ(frame_rate_hz(MotionProfile::kRotation), 20);
  EXPECT_EQ(parse_motion_profile("rotation").value(), MotionProfile::kRotation);
  Vec3 max_rate = Vec3::Zero();
  for (std::size_t i = 0; i < gt.size(); ++i) {
    ASSERT_EQ(gt[i].T_world_cam.translation(), Vec3::Zero()) << i;
    if (i == 0) continue;
    max_rate = max_rate.cwiseMax(body_rate_deg_s(gt[i - 1], gt[i], dt_s(MotionProfile::kRotation)).cwiseAbs());
  }
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_GT(max_rate[axis], 10.0) << axis;
    EXPECT_LT(max_rate[axis], 80.0) << axis;
  }
}

TEST(MotionProfiles, CarDrivesForwardAt8To12MetresPerSecond) {
  const Trajectory gt = default_gt(MotionProfile::kCar);
  const double dt = dt_s(MotionProfile::kCar);
  double sum_speed = 0.0, max_yaw_rate = 0.0;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    const double v = speed_m_s(gt[i - 1], gt[i], dt);
    EXPECT_GE(v, 8.0) << i;
    EXPECT_LE(v, 12.0) << i;
    sum_speed += v;
    max_yaw_rate = std::max(max_yaw_rate, std::abs(body_rate_deg_s(gt[i - 1], gt[i], dt).y()));
  }
  EXPECT_NEAR(sum_speed / (gt.size() - 1), 10.0, 0.5);
  // Gentle turns: a few deg/s, but not a straight line either.
  EXPECT_GT(max_yaw_rate, 2.0);
  EXPECT_LT(max_yaw_rate, 15.0);
  for (const StampedPose& s : gt) {
    const Vec3& c = s.T_world_cam.translation();
    EXPECT_NEAR(kCarCameraHeightM - c.y(), 1.6, 0.05);  // above the road (y = 1.6, y down)
    EXPECT_LT(std::abs(c.x()), 2.0);                     // inside its lane area
    const Mat3& R = s.T_world_cam.rotation();
    // Pitch and roll stay small: the optical axis and the image x axis
    // have small vertical components.
    EXPECT_LT(std::abs(R(1, 2)), std::sin(2.0 * kDegToRad));
    EXPECT_LT(std::abs(R(1, 0)), std::sin(2.0 * kDegToRad));
    EXPECT_GT(R(2, 2), std::cos(15.0 * kDegToRad));  // heading within 15 deg of the street
  }
}

TEST(MotionProfiles, DroneRotatesFastAboutEveryAxisAndStaysInTheRoom) {
  const Trajectory gt = default_gt(MotionProfile::kDrone);
  const double dt = dt_s(MotionProfile::kDrone);
  Vec3 peak = Vec3::Zero();
  double sum_speed = 0.0, max_speed = 0.0;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    peak = peak.cwiseMax(body_rate_deg_s(gt[i - 1], gt[i], dt).cwiseAbs());
    const double v = speed_m_s(gt[i - 1], gt[i], dt);
    sum_speed += v;
    max_speed = std::max(max_speed, v);
  }
  for (int axis = 0; axis < 3; ++axis) {
    EXPECT_GT(peak[axis], 35.0) << "axis " << axis;
    EXPECT_LT(peak[axis], 90.0) << "axis " << axis;
  }
  EXPECT_NEAR(sum_speed / (gt.size() - 1), 1.0, 0.4);
  EXPECT_LT(max_speed, 2.0);
  for (const StampedPose& s : gt) {
    const Vec3& c = s.T_world_cam.translation();
    EXPECT_LT(std::abs(c.x()), 1.5);
    EXPECT_LT(std::abs(c.z()), 1.2);
    EXPECT_LT(std::abs(c.y()), 0.5);
  }
}

// Runs of frames whose translation is bit-identical to the previous frame's.
std::vector<std::pair<std::size_t, std::size_t>> constant_translation_runs(const Trajectory& gt) {
  std::vector<std::pair<std::size_t, std::size_t>> runs;
  std::size_t start = 0;
  for (std::size_t i = 1; i <= gt.size(); ++i) {
    const bool same = i < gt.size() && gt[i].T_world_cam.translation() == gt[i - 1].T_world_cam.translation();
    if (!same) {
      if (i - start > 1) runs.emplace_back(start, i - 1);
      start = i;
    }
  }
  return runs;
}

TEST(MotionProfiles, HandheldHasPureRotationPans) {
  const Trajectory gt = default_gt(MotionProfile::kHandheld);
  const auto runs = constant_translation_runs(gt);
  ASSERT_GE(runs.size(), 2u);
  for (const auto& [first, last] : runs) {
    // A pan of ~30 degrees (plus hand shake) over ~1 s with the position
    // exactly constant: the pure-rotation degeneracy, on purpose.
    EXPECT_GE(last - first + 1, 20u);
    const Mat3 R_rel = gt[first].T_world_cam.rotation().transpose() * gt[last].T_world_cam.rotation();
    const double angle_deg = rotation_angle_rad(R_rel) * kRadToDeg;
    EXPECT_GT(angle_deg, 22.0);
    EXPECT_LT(angle_deg, 38.0);
    for (std::size_t i = first; i <= last; ++i) {
      EXPECT_TRUE(handheld_is_panning(i * dt_s(MotionProfile::kHandheld)) || i == last) << i;
    }
  }
  // Between pans the camera walks, slowly.
  const double dt = dt_s(MotionProfile::kHandheld);
  double max_speed = 0.0;
  int moving = 0;
  for (std::size_t i = 1; i < gt.size(); ++i) {
    const double v = speed_m_s(gt[i - 1], gt[i], dt);
    max_speed = std::max(max_speed, v);
    moving += v > 0.0;
  }
  EXPECT_GT(moving, 60);
  EXPECT_GT(max_speed, 0.4);
  EXPECT_LT(max_speed, 1.1);
}

TEST(MotionProfiles, MotionIsSmooth) {
  // No jumps: consecutive frames differ by little, and the acceleration
  // (second difference) is bounded.
  for (MotionProfile p : {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld}) {
    const Trajectory gt = default_gt(p);
    const double dt = dt_s(p);
    for (std::size_t i = 2; i < gt.size(); ++i) {
      const Vec3 a = (gt[i].T_world_cam.translation() - 2.0 * gt[i - 1].T_world_cam.translation() +
                      gt[i - 2].T_world_cam.translation()) / (dt * dt);
      EXPECT_LT(a.norm(), 6.0) << to_string(p) << " frame " << i;
      const Vec3 w0 = body_rate_deg_s(gt[i - 2], gt[i - 1], dt), w1 = body_rate_deg_s(gt[i - 1], gt[i], dt);
      EXPECT_LT((w1 - w0).norm() / dt, 400.0) << to_string(p) << " frame " << i;  // deg/s^2
    }
  }
}

TEST(MotionProfiles, ShorterSequencesArePrefixesOfLongerOnes) {
  const Trajectory short_gt = make_groundtruth(MotionProfile::kDrone, 20);
  const Trajectory long_gt = make_groundtruth(MotionProfile::kDrone, 150);
  for (std::size_t i = 0; i < short_gt.size(); ++i) {
    EXPECT_EQ(short_gt[i].t_ns, long_gt[i].t_ns);
    EXPECT_EQ(short_gt[i].T_world_cam.matrix(), long_gt[i].T_world_cam.matrix());
  }
}

}  // namespace
}  // namespace uno::synthetic
