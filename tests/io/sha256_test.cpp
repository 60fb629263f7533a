// SHA-256 against the FIPS 180-2 test vectors (appendix B: one block, two
// blocks, one million 'a'), the empty message, and every split of an
// incremental update around the padding boundaries.
#include "io/sha256.hpp"

#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/test_data.hpp"

namespace uno::io {
namespace {

std::string hex_of(const std::string& text) { return to_hex(sha256(text.data(), text.size())); }

TEST(Sha256, Fips180_2OneBlockMessage) {
  EXPECT_EQ(hex_of("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

TEST(Sha256, Fips180_2TwoBlockMessage) {
  EXPECT_EQ(hex_of("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq"),
            "248d6a61d20638b8e5c026930c3e6039a33ce45964ff2167f6ecedd419db06c1");
}

TEST(Sha256, Fips180_2LongMessage) {
  const std::string million_a(1'000'000, 'a');
  EXPECT_EQ(hex_of(million_a), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

TEST(Sha256, EmptyMessage) {
  EXPECT_EQ(to_hex(sha256(nullptr, 0)), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
}

TEST(Sha256, IncrementalEqualsOneShotForEverySplit) {
  // 130 bytes crosses two block boundaries; lengths 55, 56 and 64 are the
  // padding's edge cases (the length field fits, just fails to fit, a block).
  std::vector<std::uint8_t> bytes(130);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<std::uint8_t>(i * 131 + 7);
  for (std::size_t length : {55u, 56u, 63u, 64u, 65u, 130u}) {
    const Sha256Digest expected = sha256(bytes.data(), length);
    for (std::size_t split = 0; split <= length; ++split) {
      Sha256 hash;
      hash.update(bytes.data(), split);
      hash.update(bytes.data() + split, length - split);
      ASSERT_EQ(hash.finish(), expected) << "length " << length << " split " << split;
    }
  }
}

TEST(Sha256, FileDigestEqualsTheDigestOfItsBytes) {
  test::ScratchDir dir("sha256");
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i) + "\n";  // > one 64 KiB read chunk
  std::ofstream(dir / "f.txt", std::ios::binary) << text;
  auto digest = sha256_file((dir / "f.txt").string());
  ASSERT_TRUE(digest.ok()) << digest.error().message;
  EXPECT_EQ(to_hex(*digest), hex_of(text));
  auto missing = sha256_file((dir / "missing.txt").string());
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kInput);
}

}  // namespace
}  // namespace uno::io
