#include "foxglove_ws/websocket_frame.hpp"

namespace uno::platform {

std::size_t write_ws_header(WsOpcode opcode, std::size_t payload_bytes, std::uint8_t* out) {
  out[0] = static_cast<std::uint8_t>(0x80 | static_cast<std::uint8_t>(opcode));
  if (payload_bytes < 126) {
    out[1] = static_cast<std::uint8_t>(payload_bytes);
    return 2;
  }
  if (payload_bytes <= 0xFFFF) {
    out[1] = 126;
    out[2] = static_cast<std::uint8_t>(payload_bytes >> 8);
    out[3] = static_cast<std::uint8_t>(payload_bytes);
    return 4;
  }
  out[1] = 127;
  for (int i = 0; i < 8; ++i)
    out[2 + i] = static_cast<std::uint8_t>(static_cast<std::uint64_t>(payload_bytes) >> (56 - 8 * i));
  return kMaxWsHeaderBytes;
}

ClientFrame parse_client_frame(std::span<std::uint8_t> bytes, std::size_t max_payload_bytes) {
  ClientFrame frame;
  if (bytes.size() < 2) return frame;
  const bool fin = (bytes[0] & 0x80) != 0;
  const bool masked = (bytes[1] & 0x80) != 0;
  // Clients never need fragmentation for the few short texts of this protocol.
  if (!fin || (bytes[0] & 0x70) != 0 || !masked) {
    frame.status = ClientFrame::Status::kProtocolError;
    return frame;
  }
  frame.opcode = static_cast<WsOpcode>(bytes[0] & 0x0F);
  std::uint64_t length = bytes[1] & 0x7F;
  std::size_t at = 2;
  const std::size_t extra = length == 126 ? 2 : length == 127 ? 8 : 0;
  if (bytes.size() < at + extra + 4) return frame;
  if (extra > 0) {
    length = 0;
    for (std::size_t i = 0; i < extra; ++i) length = (length << 8) | bytes[at + i];
    at += extra;
  }
  if (length > max_payload_bytes) {
    frame.status = ClientFrame::Status::kProtocolError;
    return frame;
  }
  const std::uint8_t* mask = &bytes[at];
  at += 4;
  if (bytes.size() < at + length) return frame;
  for (std::size_t i = 0; i < length; ++i) bytes[at + i] ^= mask[i % 4];
  frame.status = ClientFrame::Status::kFrame;
  frame.payload_offset = at;
  frame.payload_bytes = static_cast<std::size_t>(length);
  frame.frame_bytes = at + frame.payload_bytes;
  return frame;
}

}  // namespace uno::platform
