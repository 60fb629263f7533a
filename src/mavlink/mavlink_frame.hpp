// MAVLink 2 framing (unsigned): STX 0xFD, payload length, incompat and
// compat flags (0), sequence, system id, component id, 24-bit message id,
// payload, CRC-16/MCRF4XX over everything after STX plus the message's
// CRC_EXTRA byte. The CRC_EXTRA is a hash of the message's field list, so a
// receiver whose definition differs rejects the frame instead of misreading
// it. As MAVLink 2 requires, trailing zero bytes of the payload are not sent
// (the receiver zero-fills them), keeping at least the first byte.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace uno::mavlink {

inline constexpr std::uint8_t kMagicV2 = 0xFD;
inline constexpr std::size_t kHeaderBytes = 10;  // STX through the message id
inline constexpr std::size_t kChecksumBytes = 2;
inline constexpr std::size_t kMaxPayloadBytes = 255;
inline constexpr std::size_t kMaxFrameBytes = kHeaderBytes + kMaxPayloadBytes + kChecksumBytes;

using FrameBuffer = std::array<std::uint8_t, kMaxFrameBytes>;

// Who sends: the ids a receiver routes by.
struct Endpoint {
  std::uint8_t system_id = 1;       // the vehicle's system (a companion computer shares it)
  std::uint8_t component_id = 197;  // MAV_COMP_ID_VISUAL_INERTIAL_ODOMETRY
};

// One message's identity: its id and the CRC_EXTRA of its definition.
struct MessageId {
  std::uint32_t id = 0;
  std::uint8_t crc_extra = 0;
};

// Writes the frame into out and returns its length in bytes (0 when the
// payload is longer than MAVLink allows).
std::size_t encode_frame(const MessageId& message, const Endpoint& from, std::uint8_t sequence,
                         std::span<const std::uint8_t> payload, FrameBuffer& out);

}  // namespace uno::mavlink
