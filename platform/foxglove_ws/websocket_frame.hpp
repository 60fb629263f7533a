// WebSocket frames (RFC 6455 5.2), bytes only: the headers of the frames
// the server sends (never masked, never fragmented) and the parsing of the
// frames a client sends (always masked; unmasked in place).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace uno::platform {

enum class WsOpcode : std::uint8_t {
  kContinuation = 0x0,
  kText = 0x1,
  kBinary = 0x2,
  kClose = 0x8,
  kPing = 0x9,
  kPong = 0xA
};

// The longest server frame header: 2 bytes and a 64-bit length.
inline constexpr std::size_t kMaxWsHeaderBytes = 10;

// Writes the header of a final, unmasked frame of payload_bytes; returns its length.
std::size_t write_ws_header(WsOpcode opcode, std::size_t payload_bytes, std::uint8_t* out);

struct ClientFrame {
  enum class Status { kIncomplete, kFrame, kProtocolError };
  Status status = Status::kIncomplete;
  WsOpcode opcode = WsOpcode::kText;
  std::size_t frame_bytes = 0;     // header + payload, to consume
  std::size_t payload_offset = 0;  // the unmasked payload within the buffer
  std::size_t payload_bytes = 0;
};

// The first frame in bytes. kIncomplete: more bytes are needed (and fit
// under max_payload_bytes); kProtocolError: unmasked, fragmented, a
// reserved bit, or a payload over max_payload_bytes; close the connection.
ClientFrame parse_client_frame(std::span<std::uint8_t> bytes, std::size_t max_payload_bytes);

}  // namespace uno::platform
