// Little-endian field readers and writers for the model file. Reading is
// bounds-checked: a read past the end fails (and keeps failing) instead of
// touching memory beyond the buffer.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace uno::nn {

class ByteReader {
 public:
  ByteReader(std::span<const std::uint8_t> bytes, std::size_t base_offset) : bytes_(bytes), base_(base_offset) {}

  bool u8(std::uint8_t& v) { return read(&v, 1); }
  bool u16(std::uint16_t& v) {
    std::uint8_t b[2];
    if (!read(b, 2)) return false;
    v = static_cast<std::uint16_t>(b[0] | (b[1] << 8));
    return true;
  }
  bool u32(std::uint32_t& v) {
    std::uint8_t b[4];
    if (!read(b, 4)) return false;
    v = static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
        (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
    return true;
  }
  bool i32(std::int32_t& v) {
    std::uint32_t u = 0;
    if (!u32(u)) return false;
    v = static_cast<std::int32_t>(u);
    return true;
  }
  bool f32(float& v) {
    std::uint32_t u = 0;
    if (!u32(u)) return false;
    v = std::bit_cast<float>(u);
    return true;
  }
  // A view of the next n bytes.
  bool view(std::size_t n, std::span<const std::uint8_t>& out) {
    if (n > bytes_.size() - pos_) return false;
    out = bytes_.subspan(pos_, n);
    pos_ += n;
    return true;
  }

  std::size_t remaining() const { return bytes_.size() - pos_; }
  std::size_t file_offset() const { return base_ + pos_; }

 private:
  bool read(std::uint8_t* out, std::size_t n) {
    if (n > bytes_.size() - pos_) return false;
    for (std::size_t i = 0; i < n; ++i) out[i] = bytes_[pos_ + i];
    pos_ += n;
    return true;
  }

  std::span<const std::uint8_t> bytes_;
  std::size_t base_ = 0;
  std::size_t pos_ = 0;
};

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<std::uint8_t>& out) : out_(out) {}
  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v) {
    u8(static_cast<std::uint8_t>(v));
    u8(static_cast<std::uint8_t>(v >> 8));
  }
  void u32(std::uint32_t v) {
    for (int k = 0; k < 4; ++k) u8(static_cast<std::uint8_t>(v >> (8 * k)));
  }
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void f32(float v) { u32(std::bit_cast<std::uint32_t>(v)); }

 private:
  std::vector<std::uint8_t>& out_;
};

}  // namespace uno::nn
