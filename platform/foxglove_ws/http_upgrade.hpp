// The HTTP request that opens a WebSocket (RFC 6455 4.1), as the Foxglove
// app and @foxglove/ws-protocol send it: GET with Upgrade: websocket, a
// Sec-WebSocket-Key, and Sec-WebSocket-Protocol listing
// foxglove.websocket.v1, the subprotocol the server must select.
#pragma once

#include <cstddef>
#include <string_view>

namespace uno::platform {

inline constexpr std::string_view kFoxgloveSubprotocol = "foxglove.websocket.v1";

struct UpgradeRequest {
  enum class Status { kIncomplete, kAccept, kReject };
  Status status = Status::kIncomplete;
  std::size_t request_bytes = 0;  // through the blank line
  std::string_view key;           // Sec-WebSocket-Key (kAccept), viewing the request
  const char* reason = "";        // kReject: why, for the 400 response
};

UpgradeRequest parse_upgrade_request(std::string_view bytes);

// The response to write: "101 Switching Protocols" with the accept key and
// the subprotocol, or "400 Bad Request" with the reason. Returns its
// length (0 if it does not fit in capacity).
std::size_t format_upgrade_response(const UpgradeRequest& request, char* out, std::size_t capacity);

}  // namespace uno::platform
