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
