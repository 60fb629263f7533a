// The two MAVLink messages uno sends, as plain values, and their payloads
// in MAVLink wire order (fields sorted by type size, largest first;
// MAVLink 2 extension fields last, in definition order), little-endian.
//
// A hand-written encoder of two messages rather than the MAVLink C library:
// Debian packages no MAVLink library, and the generated headers would be a
// vendored tree of thousands of messages for these two. The byte layout is
// checked against an implementation nobody on this team wrote
// (tests/mavlink: the npm package node-mavlink decodes uno's frames).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "mavlink/mavlink_frame.hpp"

namespace uno::mavlink {

// MAV_FRAME values (common.xml).
inline constexpr std::uint8_t kFrameLocalFrd = 20;  // MAV_FRAME_LOCAL_FRD: world, Z down, arbitrary heading
inline constexpr std::uint8_t kFrameBodyFrd = 12;   // MAV_FRAME_BODY_FRD: forward, right, down, on the vehicle
// MAV_ESTIMATOR_TYPE_VISION: vision only, no inertial data.
inline constexpr std::uint8_t kEstimatorVision = 2;

// ODOMETRY (#331). Position and attitude of the body (child frame) in
// frame_id, velocities in child_frame_id; NaN where unknown, as the
// message's definition allows (covariance: NaN in its first element).
struct OdometryMessage {
  std::uint64_t time_usec = 0;
  std::array<float, 3> position_m{};                    // x, y, z
  std::array<float, 4> q_wxyz{1.0f, 0.0f, 0.0f, 0.0f};  // body to frame_id
  std::array<float, 3> velocity_m_s{};                  // vx, vy, vz
  std::array<float, 3> angular_rate_rad_s{};            // rollspeed, pitchspeed, yawspeed
  std::array<float, 21> pose_covariance{};              // upper-right triangle, row-major
  std::array<float, 21> velocity_covariance{};
  std::uint8_t frame_id = kFrameLocalFrd;
  std::uint8_t child_frame_id = kFrameBodyFrd;
  std::uint8_t reset_counter = 0;
  std::uint8_t estimator_type = kEstimatorVision;
  std::int8_t quality = 0;  // percent; -1 = failed, 0 = unknown
};

inline constexpr MessageId kOdometryId{331, 91};
inline constexpr std::size_t kOdometryPayloadBytes = 233;

// HEARTBEAT (#0): who uno is on the link (an onboard computer, no autopilot).
struct HeartbeatMessage {
  std::uint32_t custom_mode = 0;
  std::uint8_t type = 18;      // MAV_TYPE_ONBOARD_CONTROLLER
  std::uint8_t autopilot = 8;  // MAV_AUTOPILOT_INVALID: not a flight controller
  std::uint8_t base_mode = 0;
  std::uint8_t system_status = 4;    // MAV_STATE_ACTIVE
  std::uint8_t mavlink_version = 3;  // the protocol's fixed value
};

inline constexpr MessageId kHeartbeatId{0, 50};
inline constexpr std::size_t kHeartbeatPayloadBytes = 9;

using OdometryPayload = std::array<std::uint8_t, kOdometryPayloadBytes>;
using HeartbeatPayload = std::array<std::uint8_t, kHeartbeatPayloadBytes>;

void pack(const OdometryMessage& message, OdometryPayload& out);
void pack(const HeartbeatMessage& message, HeartbeatPayload& out);

// The whole frame of one message (length in bytes).
std::size_t encode(const OdometryMessage& message, const Endpoint& from, std::uint8_t sequence, FrameBuffer& out);
std::size_t encode(const HeartbeatMessage& message, const Endpoint& from, std::uint8_t sequence, FrameBuffer& out);

}  // namespace uno::mavlink
