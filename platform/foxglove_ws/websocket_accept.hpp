// The server's half of the WebSocket opening handshake (RFC 6455 4.2.2):
// Sec-WebSocket-Accept is base64(SHA-1(key + the RFC's GUID)). SHA-1 is
// here only because the handshake demands it; it protects nothing.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace uno::platform {

// 28 base64 characters and a terminating NUL.
using AcceptKey = std::array<char, 29>;

AcceptKey websocket_accept(std::string_view client_key);

// SHA-1 of bytes (exposed for the test vectors).
std::array<std::uint8_t, 20> sha1(std::string_view bytes);

}  // namespace uno::platform
