#include "mavlink/mavlink_messages.hpp"

#include <bit>
#include <limits>

namespace uno::mavlink {
namespace {

static_assert(std::numeric_limits<float>::is_iec559, "MAVLink floats are IEEE-754 binary32");

// Writes little-endian fields one after another, whatever the host's order.
class PayloadWriter {
 public:
  explicit PayloadWriter(std::span<std::uint8_t> out) : out_(out) {}
  void u8(std::uint8_t v) { out_[at_++] = v; }
  void u32(std::uint32_t v) {
    for (int i = 0; i < 4; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void u64(std::uint64_t v) {
    for (int i = 0; i < 8; ++i) u8(static_cast<std::uint8_t>(v >> (8 * i)));
  }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }
  template <std::size_t N>
  void f32s(const std::array<float, N>& values) {
    for (float v : values) f32(v);
  }
  std::size_t written() const { return at_; }

 private:
  std::span<std::uint8_t> out_;
  std::size_t at_ = 0;
};

}  // namespace

void pack(const OdometryMessage& m, OdometryPayload& out) {
  PayloadWriter w(out);
  w.u64(m.time_usec);
  w.f32s(m.position_m);
  w.f32s(m.q_wxyz);
  w.f32s(m.velocity_m_s);
  w.f32s(m.angular_rate_rad_s);
  w.f32s(m.pose_covariance);
  w.f32s(m.velocity_covariance);
  w.u8(m.frame_id);
  w.u8(m.child_frame_id);
  // MAVLink 2 extensions, in definition order.
  w.u8(m.reset_counter);
  w.u8(m.estimator_type);
  w.u8(static_cast<std::uint8_t>(m.quality));
}

void pack(const HeartbeatMessage& m, HeartbeatPayload& out) {
  PayloadWriter w(out);
  w.u32(m.custom_mode);
  w.u8(m.type);
  w.u8(m.autopilot);
  w.u8(m.base_mode);
  w.u8(m.system_status);
  w.u8(m.mavlink_version);
}

std::size_t encode(const OdometryMessage& message, const Endpoint& from, std::uint8_t sequence, FrameBuffer& out) {
  OdometryPayload payload;
  pack(message, payload);
  return encode_frame(kOdometryId, from, sequence, payload, out);
}

std::size_t encode(const HeartbeatMessage& message, const Endpoint& from, std::uint8_t sequence, FrameBuffer& out) {
  HeartbeatPayload payload;
  pack(message, payload);
  return encode_frame(kHeartbeatId, from, sequence, payload, out);
}

}  // namespace uno::mavlink
