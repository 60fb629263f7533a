// Base64 (RFC 4648, with padding): the WebSocket accept key, and the
// bytes fields of Foxglove's JSON messages (an image's pixels).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace uno::io {

constexpr std::size_t base64_length(std::size_t bytes) { return (bytes + 2) / 3 * 4; }

// Writes base64_length(bytes.size()) characters to out (no terminator); returns that length.
std::size_t base64_encode(std::span<const std::uint8_t> bytes, char* out);

}  // namespace uno::io
