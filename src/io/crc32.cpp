#include "io/crc32.hpp"

#include <array>
#include <cstdio>

#include "io/little_endian.hpp"

namespace uno::io {
namespace {

constexpr std::uint32_t kReflectedPolynomial = 0xEDB88320u;
// Slicing-by-8 (Intel's method): eight bytes per step through eight tables.
// Byte-at-a-time ran at ~390 MB/s and was 95 % of replaying a KITTI log;
// this is several times faster, for 8 KB of constant tables.
constexpr int kSlices = 8;
using Tables = std::array<std::array<std::uint32_t, 256>, kSlices>;

// Built at compile time: no start-up cost and no mutable global state.
constexpr Tables make_tables() {
  Tables t{};
  for (std::uint32_t i = 0; i < 256; ++i) {
    std::uint32_t c = i;
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) != 0 ? kReflectedPolynomial ^ (c >> 1) : c >> 1;
    t[0][i] = c;
  }
  // t[k][i]: the CRC contribution of byte i followed by k zero bytes.
  for (int k = 1; k < kSlices; ++k) {
    for (std::uint32_t i = 0; i < 256; ++i) t[k][i] = (t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFu];
  }
  return t;
}

constexpr Tables kTables = make_tables();

}  // namespace

void Crc32::update(const void* data, std::size_t size) {
  const auto* p = static_cast<const std::uint8_t*>(data);
  std::uint32_t c = state_;
  // Loads are byte-wise little-endian (not a u32 cast), so the result
  // cannot depend on the host's byte order or alignment rules.
  for (; size >= kSlices; size -= kSlices, p += kSlices) {
    const std::uint32_t lo = load_u32_le(p) ^ c;
    const std::uint32_t hi = load_u32_le(p + 4);
    c = kTables[7][lo & 0xFFu] ^ kTables[6][(lo >> 8) & 0xFFu] ^ kTables[5][(lo >> 16) & 0xFFu] ^ kTables[4][lo >> 24] ^
        kTables[3][hi & 0xFFu] ^ kTables[2][(hi >> 8) & 0xFFu] ^ kTables[1][(hi >> 16) & 0xFFu] ^ kTables[0][hi >> 24];
  }
  for (; size > 0; --size, ++p) c = kTables[0][(c ^ *p) & 0xFFu] ^ (c >> 8);
  state_ = c;
}

std::uint32_t crc32(const void* data, std::size_t size) {
  Crc32 crc;
  crc.update(data, size);
  return crc.value();
}

std::string crc_mismatch_text(std::uint32_t stored, std::uint32_t computed) {
  char text[64];
  std::snprintf(text, sizeof text, "CRC mismatch (stored 0x%08x, computed 0x%08x)", stored, computed);
  return text;
}

}  // namespace uno::io
