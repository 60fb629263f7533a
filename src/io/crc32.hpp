// CRC-32 (IEEE 802.3 / zlib / PNG: reflected polynomial 0xEDB88320, initial
// value and final xor 0xFFFFFFFF), table-driven (slicing-by-8).
//
// Our own ~50 lines instead of zlib: the replay log needs nothing else from
// zlib, and a dependency-free checksum keeps the log format readable on a
// target that ships without it. The check value is the standard one:
// crc32("123456789") == 0xCBF43926, so any other implementation (zlib's
// crc32(), Python's binascii.crc32) verifies a log's records.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace uno::io {

// Incremental form, for a record checksummed piece by piece (header, then
// the payload row by row) without first copying it into one buffer.
class Crc32 {
 public:
  void update(const void* data, std::size_t size);
  std::uint32_t value() const { return ~state_; }

 private:
  std::uint32_t state_ = 0xFFFFFFFFu;
};

std::uint32_t crc32(const void* data, std::size_t size);

// "CRC mismatch (stored 0x........, computed 0x........)": the one wording
// every checksummed structure reports a damaged block with.
std::string crc_mismatch_text(std::uint32_t stored, std::uint32_t computed);

}  // namespace uno::io
