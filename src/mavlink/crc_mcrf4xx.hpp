// CRC-16/MCRF4XX, the checksum of every MAVLink frame (the MAVLink
// documentation calls it X.25; poly 0x1021 reflected as 0x8408, initial
// value 0xFFFF, no final xor). Check value: crc("123456789") == 0x6F91.
// Bitwise rather than table-driven: a frame is under 300 bytes, and a
// table would be 512 bytes of cache for nothing measurable.
#pragma once

#include <cstddef>
#include <cstdint>

namespace uno::mavlink {

class CrcMcrf4xx {
 public:
  // The byte-at-a-time accumulation of the MAVLink reference: the same
  // result as shifting each bit through the reflected polynomial.
  void update(std::uint8_t byte) {
    std::uint8_t tmp = byte ^ static_cast<std::uint8_t>(state_ & 0xFF);
    tmp = static_cast<std::uint8_t>(tmp ^ (tmp << 4));
    state_ = static_cast<std::uint16_t>((state_ >> 8) ^ (tmp << 8) ^ (tmp << 3) ^ (tmp >> 4));
  }
  void update(const std::uint8_t* data, std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) update(data[i]);
  }
  std::uint16_t value() const { return state_; }

 private:
  std::uint16_t state_ = 0xFFFF;
};

}  // namespace uno::mavlink
