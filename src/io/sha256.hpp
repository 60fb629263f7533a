// SHA-256 (FIPS 180-4; the test vectors are FIPS 180-2's), for checking
// that a replay wrote the trajectory it wrote before, and for golden-hash
// tests: a 64-character digest is easier to keep in a test than a file.
//
// Our own ~100 lines, like CRC32 (crc32.hpp), rather than an OpenSSL
// dependency: nothing else in uno needs a crypto library. Not constant-time,
// and not meant to be: it checks files, it protects no secret.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "uno/result.hpp"

namespace uno::io {

using Sha256Digest = std::array<std::uint8_t, 32>;

// Incremental form: update() with the bytes in any split, then finish()
// once (it pads; the object must not be updated afterwards).
class Sha256 {
 public:
  Sha256();
  void update(const void* data, std::size_t size);
  Sha256Digest finish();

 private:
  static constexpr std::size_t kBlockBytes = 64;
  void compress(const std::uint8_t* block);

  std::array<std::uint32_t, 8> state_{};
  std::array<std::uint8_t, kBlockBytes> block_{};
  std::size_t block_used_ = 0;
  std::uint64_t total_bytes_ = 0;
};

Sha256Digest sha256(const void* data, std::size_t size);

// Lower-case hex, 64 characters (what sha256sum prints).
std::string to_hex(const Sha256Digest& digest);

// The digest of a whole file, read in fixed-size chunks; a missing file is
// kInput naming it.
Result<Sha256Digest> sha256_file(const std::string& path);

}  // namespace uno::io
