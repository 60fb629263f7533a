#include "mavlink/odometry_stream.hpp"

#include <limits>

namespace uno::mavlink {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

// Rows: FRD axes in optical coordinates (forward = z, right = x, down = y).
Mat3 R_frd_optical() {
  Mat3 R;
  R << 0, 0, 1, 1, 0, 0, 0, 1, 0;
  return R;
}

std::array<float, 3> to_floats(const Vec3& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

void set_unknown(std::array<float, 3>& v) { v = {kNaN, kNaN, kNaN}; }

}  // namespace

SE3 frd_pose(const SE3& T_world_cam) {
  const Mat3 R = R_frd_optical();
  return SE3(R * T_world_cam.rotation() * R.transpose(), R * T_world_cam.translation());
}

OdometryMessage OdometryStream::next(const PoseEstimate& estimate) {
  OdometryMessage m;
  m.time_usec = static_cast<std::uint64_t>((estimate.t_ns + 500) / 1000);  // to the nearest microsecond
  m.pose_covariance[0] = kNaN;
  m.velocity_covariance[0] = kNaN;
  set_unknown(m.velocity_m_s);
  set_unknown(m.angular_rate_rad_s);
  if (!estimate.has_pose()) {
    has_previous_ = false;
    set_unknown(m.position_m);
    m.q_wxyz = {kNaN, kNaN, kNaN, kNaN};
    m.reset_counter = reset_counter_;
    m.quality = kQualityFailed;
    return m;
  }
  if (estimate.state == TrackingState::kRecovered) {
    ++reset_counter_;  // wraps at 256, as the field does
    has_previous_ = false;
  }
  const SE3 T_frd_body = frd_pose(estimate.T_world_cam);
  m.position_m = to_floats(T_frd_body.translation());
  const Quat q = T_frd_body.quaternion();
  m.q_wxyz = {static_cast<float>(q.w()), static_cast<float>(q.x()), static_cast<float>(q.y()),
              static_cast<float>(q.z())};
  const TimeNs dt_ns = estimate.t_ns - previous_t_ns_;
  if (has_previous_ && dt_ns > 0) {
    const double dt_s = static_cast<double>(dt_ns) * 1e-9;
    const Mat3& R_frd_body = T_frd_body.rotation();
    const Vec3 v_frd = (T_frd_body.translation() - previous_T_frd_body_.translation()) / dt_s;
    m.velocity_m_s = to_floats(R_frd_body.transpose() * v_frd);
    m.angular_rate_rad_s = to_floats(so3_log(previous_T_frd_body_.rotation().transpose() * R_frd_body) / dt_s);
  }
  m.reset_counter = reset_counter_;
  m.quality = estimate.state == TrackingState::kTracking ? kQualityTracking : kQualityNewMap;
  has_previous_ = true;
  previous_T_frd_body_ = T_frd_body;
  previous_t_ns_ = estimate.t_ns;
  return m;
}

}  // namespace uno::mavlink
