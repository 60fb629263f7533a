#include "synthetic/motion.hpp"

#include <array>
#include <cmath>

#include "synthetic/det_math.hpp"
#include "synthetic/scene.hpp"

namespace uno::synthetic {
namespace {

constexpr double kTwoPi = 2.0 * kPi;

// A * sin(2 pi t / period + phase) and its time derivative.
struct Wave {
  double amplitude;
  double period_s;
  double phase_rad;

  double at(double t) const { return amplitude * det_sin(kTwoPi * t / period_s + phase_rad); }
  double rate(double t) const {
    return amplitude * (kTwoPi / period_s) * det_cos(kTwoPi * t / period_s + phase_rad);
  }
};

template <std::size_t N>
double sum_at(const std::array<Wave, N>& waves, double t) {
  double s = 0.0;
  for (const Wave& w : waves) s += w.at(t);
  return s;
}

template <std::size_t N>
double sum_rate(const std::array<Wave, N>& waves, double t) {
  double s = 0.0;
  for (const Wave& w : waves) s += w.rate(t);
  return s;
}

Mat3 yaw_pitch_roll(double yaw_rad, double pitch_rad, double roll_rad) {
  // Positive pitch lifts the optical axis (towards -y, up).
  return rotation_about_y(yaw_rad) * rotation_about_x(pitch_rad) * rotation_about_z(roll_rad);
}

// ---- car -------------------------------------------------------------------
// Forward speed 10 +- 1.5 m/s; the lateral weave adds at most ~1.2 m/s, so
// the speed stays within 8-12 m/s. The heading follows the velocity.
constexpr double kCarMeanSpeed = 10.0;
constexpr Wave kCarSpeedWave = {1.5, 7.0, 0.0};
constexpr std::array<Wave, 2> kCarLateral = {{{1.0, 9.0, 0.0}, {0.35, 4.3, 1.0}}};
constexpr std::array<Wave, 2> kCarBounce = {{{0.015, 1.3, 0.0}, {0.01, 0.7, 2.0}}};
constexpr std::array<Wave, 2> kCarPitch = {{{0.8 * kDegToRad, 1.9, 0.3}, {0.3 * kDegToRad, 0.8, 0.0}}};
constexpr std::array<Wave, 1> kCarRoll = {{{0.6 * kDegToRad, 2.7, 1.2}}};

SE3 car_pose(double t) {
  // z(t) integrates kCarMeanSpeed + A sin(2 pi t / P) in closed form.
  const double omega = kTwoPi / kCarSpeedWave.period_s;
  const double z = kCarMeanSpeed * t + kCarSpeedWave.amplitude / omega * (1.0 - det_cos(omega * t));
  const double dz = kCarMeanSpeed + kCarSpeedWave.at(t);
  const double x = sum_at(kCarLateral, t);
  const double dx = sum_rate(kCarLateral, t);
  const double y = sum_at(kCarBounce, t);
  // Heading from the velocity direction, without atan2.
  const double inv_speed = 1.0 / std::sqrt(dx * dx + dz * dz);
  const double sin_h = dx * inv_speed, cos_h = dz * inv_speed;
  Mat3 R_heading;
  R_heading << cos_h, 0.0, sin_h, 0.0, 1.0, 0.0, -sin_h, 0.0, cos_h;
  const Mat3 R = R_heading * rotation_about_x(sum_at(kCarPitch, t)) * rotation_about_z(sum_at(kCarRoll, t));
  return SE3(R, Vec3(x, y, z));
}

// ---- drone -----------------------------------------------------------------
// Each rotation axis: a slow large swing plus a faster small one, peak rates
// ~60 deg/s. Translation ~1 m/s, within ~1 m of the room centre.
constexpr std::array<Wave, 2> kDroneX = {{{0.9, 6.5, 0.0}, {0.15, 2.3, 0.4}}};
constexpr std::array<Wave, 1> kDroneY = {{{0.3, 3.1, 1.1}}};
constexpr std::array<Wave, 2> kDroneZ = {{{0.7, 5.2, 0.8}, {0.12, 1.9, 2.0}}};
constexpr std::array<Wave, 2> kDroneYaw = {{{36.0 * kDegToRad, 5.5, 0.0}, {5.0 * kDegToRad, 1.5, 0.5}}};
constexpr std::array<Wave, 2> kDronePitch = {{{15.0 * kDegToRad, 2.6, 0.7}, {4.0 * kDegToRad, 1.1, 1.3}}};
constexpr std::array<Wave, 2> kDroneRoll = {{{14.0 * kDegToRad, 2.2, 1.9}, {3.0 * kDegToRad, 0.9, 0.0}}};

SE3 drone_pose(double t) {
  const Vec3 p(sum_at(kDroneX, t), sum_at(kDroneY, t), sum_at(kDroneZ, t));
  return SE3(yaw_pitch_roll(sum_at(kDroneYaw, t), sum_at(kDronePitch, t), sum_at(kDroneRoll, t)), p);
}

// ---- handheld --------------------------------------------------------------
// A cycle of four (walk, pan) pairs around a 0.8 x 0.6 m rectangle, facing
// the desks at +z (walking peaks below 1 m/s); each pan turns by up to 30
// degrees on the spot.
constexpr double kWalkS = 1.6;
constexpr double kPanS = 1.0;
constexpr double kLegS = kWalkS + kPanS;
constexpr int kLegs = 4;
constexpr std::array<std::array<double, 2>, kLegs> kWaypointsXZ = {{{-0.4, -1.1}, {0.4, -1.1}, {0.4, -0.5}, {-0.4, -0.5}}};
// Yaw while walking leg i; the pan after leg i turns to the yaw of leg i+1.
constexpr std::array<double, kLegs> kLegYaw = {0.0, 30.0 * kDegToRad, 0.0, -30.0 * kDegToRad};
constexpr double kHandheldPitch = -8.0 * kDegToRad;  // looking slightly down at the desks
constexpr double kStepBobM = 0.012;
constexpr double kStepsPerLeg = 2.0;
constexpr std::array<Wave, 2> kShakeYaw = {{{0.5 * kDegToRad, 1.7, 0.2}, {0.2 * kDegToRad, 0.45, 1.0}}};
constexpr std::array<Wave, 2> kShakePitch = {{{0.8 * kDegToRad, 1.3, 0.0}, {0.3 * kDegToRad, 0.33, 2.1}}};
constexpr std::array<Wave, 1> kShakeRoll = {{{0.6 * kDegToRad, 2.1, 0.9}}};

struct HandheldPhase {
  int leg;         // 0..3
  bool panning;    // else walking
  double u;        // progress in [0, 1) within the walk or pan
};

HandheldPhase handheld_phase(double t) {
  const double cycle = kLegS * kLegs;
  const double tc = t - std::floor(t / cycle) * cycle;
  int leg = static_cast<int>(std::floor(tc / kLegS));
  if (leg >= kLegs) leg = kLegs - 1;
  const double tl = tc - leg * kLegS;
  if (tl < kWalkS) return {leg, false, tl / kWalkS};
  return {leg, true, (tl - kWalkS) / kPanS};
}

Vec3 waypoint(int i) {
  const auto& p = kWaypointsXZ[static_cast<std::size_t>(i % kLegs)];
  return Vec3(p[0], 0.0, p[1]);
}

SE3 handheld_pose(double t) {
  const HandheldPhase ph = handheld_phase(t);
  const int next = (ph.leg + 1) % kLegs;
  Vec3 p;
  double yaw;
  if (ph.panning) {
    // Pure rotation: the position is the waypoint itself, bit for bit.
    p = waypoint(next);
    const double from = kLegYaw[static_cast<std::size_t>(ph.leg)];
    const double to = kLegYaw[static_cast<std::size_t>(next)];
    yaw = from + (to - from) * smootherstep(ph.u);
  } else {
    const Vec3 a = waypoint(ph.leg), b = waypoint(next);
    p = a + (b - a) * smootherstep(ph.u);
    // Two steps per leg; the bob vanishes at both ends of the walk.
    const double step = det_sin(kPi * kStepsPerLeg * ph.u);
    p.y() -= kStepBobM * step * step;
    yaw = kLegYaw[static_cast<std::size_t>(ph.leg)];
  }
  const Mat3 R = yaw_pitch_roll(yaw + sum_at(kShakeYaw, t), kHandheldPitch + sum_at(kShakePitch, t),
                                sum_at(kShakeRoll, t));
  return SE3(R, p);
}

// ---- rotation --------------------------------------------------------------
// Yaw sweeps +-40 deg, pitch and roll smaller, incommensurate periods; peak
// rates ~45 deg/s. The position is the origin, bit for bit.
constexpr std::array<Wave, 2> kRotationYaw = {{{40.0 * kDegToRad, 6.0, 0.0}, {6.0 * kDegToRad, 1.7, 0.9}}};
constexpr std::array<Wave, 2> kRotationPitch = {{{12.0 * kDegToRad, 3.7, 0.4}, {3.0 * kDegToRad, 1.3, 2.2}}};
constexpr std::array<Wave, 1> kRotationRoll = {{{8.0 * kDegToRad, 2.9, 1.5}}};

SE3 rotation_pose(double t) {
  return SE3(yaw_pitch_roll(sum_at(kRotationYaw, t), sum_at(kRotationPitch, t), sum_at(kRotationRoll, t)),
             Vec3::Zero());
}

constexpr ProfileSpec kCarSpec = {10, 120, 600};
constexpr ProfileSpec kDroneSpec = {20, 150, 6000};
constexpr ProfileSpec kHandheldSpec = {30, 150, 9000};
constexpr ProfileSpec kRotationSpec = {20, 150, 6000};

}  // namespace

const ProfileSpec& profile_spec(MotionProfile profile) {
  switch (profile) {
    case MotionProfile::kCar: return kCarSpec;
    case MotionProfile::kDrone: return kDroneSpec;
    case MotionProfile::kHandheld: return kHandheldSpec;
    case MotionProfile::kRotation: return kRotationSpec;
  }
  return kCarSpec;
}

SE3 profile_pose(MotionProfile profile, double t_s) {
  switch (profile) {
    case MotionProfile::kCar: return car_pose(t_s);
    case MotionProfile::kDrone: return drone_pose(t_s);
    case MotionProfile::kHandheld: return handheld_pose(t_s);
    case MotionProfile::kRotation: return rotation_pose(t_s);
  }
  return SE3();
}

TimeNs frame_time_ns(MotionProfile profile, std::uint64_t index) {
  return static_cast<TimeNs>(index) * kNsPerSecond / profile_spec(profile).rate_hz;
}

Trajectory make_groundtruth(MotionProfile profile, int frames) {
  Trajectory gt;
  gt.reserve(static_cast<std::size_t>(frames));
  const double rate = profile_spec(profile).rate_hz;
  for (int i = 0; i < frames; ++i) {
    // The pose is taken at the exact frame time i / rate, the stamp rounded to ns.
    gt.push_back({frame_time_ns(profile, static_cast<std::uint64_t>(i)), profile_pose(profile, i / rate)});
  }
  return gt;
}

bool handheld_is_panning(double t_s) { return handheld_phase(t_s).panning; }

}  // namespace uno::synthetic
