// CRC-32/IEEE: the standard check value (so zlib, Python and every other
// implementation agree with the logs' checksums) and incremental updates.
#include "io/crc32.hpp"

#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace uno::io {
namespace {

TEST(Crc32, StandardCheckValue) {
  const char* text = "123456789";
  EXPECT_EQ(crc32(text, std::strlen(text)), 0xCBF43926u);
  EXPECT_EQ(crc32(nullptr, 0), 0u);
  const std::string fox = "The quick brown fox jumps over the lazy dog";
  EXPECT_EQ(crc32(fox.data(), fox.size()), 0x414FA339u);  // zlib.crc32
}

TEST(Crc32, IncrementalEqualsOneShot) {
  std::vector<std::uint8_t> bytes(1000);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 37 + (i >> 3));
  Crc32 crc;
  for (std::size_t start = 0; start < bytes.size(); start += 77) {
    crc.update(bytes.data() + start, std::min<std::size_t>(77, bytes.size() - start));
  }
  EXPECT_EQ(crc.value(), crc32(bytes.data(), bytes.size()));
}

// Bit by bit, straight from the definition: the reference for the
// slicing-by-8 tables at every length and alignment.
std::uint32_t bitwise_crc32(const std::uint8_t* data, std::size_t size) {
  std::uint32_t c = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < size; ++i) {
    c ^= data[i];
    for (int bit = 0; bit < 8; ++bit) c = (c & 1u) != 0 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return ~c;
}

TEST(Crc32, MatchesTheBitwiseDefinitionAtEveryLengthAndAlignment) {
  std::vector<std::uint8_t> bytes(80);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>((i * 151 + 7) ^ (i >> 2));
  for (std::size_t offset = 0; offset < 8; ++offset) {
    for (std::size_t size = 0; offset + size <= bytes.size(); ++size) {
      ASSERT_EQ(crc32(bytes.data() + offset, size), bitwise_crc32(bytes.data() + offset, size))
          << "offset " << offset << " size " << size;
    }
  }
}

TEST(Crc32, DetectsEverySingleBitFlip) {
  std::vector<std::uint8_t> bytes(64, 0x5A);
  const std::uint32_t reference = crc32(bytes.data(), bytes.size());
  for (std::size_t i = 0; i < bytes.size() * 8; ++i) {
    bytes[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
    EXPECT_NE(crc32(bytes.data(), bytes.size()), reference) << "bit " << i;
    bytes[i / 8] ^= static_cast<std::uint8_t>(1u << (i % 8));
  }
}

}  // namespace
}  // namespace uno::io
