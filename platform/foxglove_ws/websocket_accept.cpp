#include "foxglove_ws/websocket_accept.hpp"

#include <algorithm>
#include <cstring>

#include "io/base64.hpp"

namespace uno::platform {
namespace {

constexpr std::string_view kHandshakeGuid = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";
constexpr std::size_t kBlockBytes = 64;

std::uint32_t rotl(std::uint32_t x, int n) { return (x << n) | (x >> (32 - n)); }

void compress(std::array<std::uint32_t, 5>& h, const std::uint8_t* block) {
  std::uint32_t w[80];
  for (int i = 0; i < 16; ++i) {
    w[i] = (std::uint32_t{block[4 * i]} << 24) | (std::uint32_t{block[4 * i + 1]} << 16) |
           (std::uint32_t{block[4 * i + 2]} << 8) | std::uint32_t{block[4 * i + 3]};
  }
  for (int i = 16; i < 80; ++i) w[i] = rotl(w[i - 3] ^ w[i - 8] ^ w[i - 14] ^ w[i - 16], 1);
  std::uint32_t a = h[0], b = h[1], c = h[2], d = h[3], e = h[4];
  for (int i = 0; i < 80; ++i) {
    std::uint32_t f = 0, k = 0;
    if (i < 20) {
      f = (b & c) | (~b & d), k = 0x5A827999u;
    } else if (i < 40) {
      f = b ^ c ^ d, k = 0x6ED9EBA1u;
    } else if (i < 60) {
      f = (b & c) | (b & d) | (c & d), k = 0x8F1BBCDCu;
    } else {
      f = b ^ c ^ d, k = 0xCA62C1D6u;
    }
    const std::uint32_t t = rotl(a, 5) + f + e + k + w[i];
    e = d, d = c, c = rotl(b, 30), b = a, a = t;
  }
  h[0] += a, h[1] += b, h[2] += c, h[3] += d, h[4] += e;
}

}  // namespace

std::array<std::uint8_t, 20> sha1(std::string_view bytes) {
  std::array<std::uint32_t, 5> h{0x67452301u, 0xEFCDAB89u, 0x98BADCFEu, 0x10325476u, 0xC3D2E1F0u};
  std::size_t done = 0;
  for (; done + kBlockBytes <= bytes.size(); done += kBlockBytes) {
    compress(h, reinterpret_cast<const std::uint8_t*>(bytes.data() + done));
  }
  // The tail, the 0x80 marker and the length in bits: one or two blocks.
  std::uint8_t tail[2 * kBlockBytes] = {};
  const std::size_t rest = bytes.size() - done;
  std::memcpy(tail, bytes.data() + done, rest);
  tail[rest] = 0x80;
  const std::size_t tail_bytes = rest + 9 <= kBlockBytes ? kBlockBytes : 2 * kBlockBytes;
  const std::uint64_t bits = static_cast<std::uint64_t>(bytes.size()) * 8;
  for (int i = 0; i < 8; ++i) tail[tail_bytes - 1 - i] = static_cast<std::uint8_t>(bits >> (8 * i));
  for (std::size_t b = 0; b < tail_bytes; b += kBlockBytes) compress(h, tail + b);
  std::array<std::uint8_t, 20> digest{};
  for (int i = 0; i < 20; ++i) digest[i] = static_cast<std::uint8_t>(h[i / 4] >> (24 - 8 * (i % 4)));
  return digest;
}

AcceptKey websocket_accept(std::string_view client_key) {
  // Keys are 24 base64 characters; anything longer is cut, and then fails the client's own check.
  char joined[128];
  const std::size_t key_bytes = std::min(client_key.size(), sizeof joined - kHandshakeGuid.size());
  std::memcpy(joined, client_key.data(), key_bytes);
  std::memcpy(joined + key_bytes, kHandshakeGuid.data(), kHandshakeGuid.size());
  const auto digest = sha1(std::string_view(joined, key_bytes + kHandshakeGuid.size()));
  AcceptKey out{};
  out[io::base64_encode(digest, out.data())] = '\0';
  return out;
}

}  // namespace uno::platform
