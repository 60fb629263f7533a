// The replay log reader (.unolog): open, then every record until the end or
// the first error. The first input byte chooses whether the header's and
// the records' CRCs are recomputed before reading: without that, nearly
// every mutation would stop at a checksum and the code behind it would
// never run.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "io/crc32.hpp"
#include "io/unolog_format.hpp"
#include "io/unolog_reader.hpp"

namespace {

constexpr std::uint8_t kResealHeader = 1;
constexpr std::uint8_t kResealRecords = 2;
// Enough for every record of the inputs the fuzzer grows (and more than
// any seed holds); a log that keeps delivering past it is still read.
constexpr int kMaxRecordsRead = 4096;

void reseal_header(std::vector<std::uint8_t>& log) {
  if (log.size() < uno::io::kMinHeaderBytes) return;
  const std::uint32_t header_bytes = uno::fuzz::read_u32(log.data() + uno::io::kHeaderBytesOffset);
  if (header_bytes < uno::io::kCrcBytes || header_bytes > log.size()) return;
  const std::size_t body = header_bytes - uno::io::kCrcBytes;
  uno::fuzz::write_u32(log.data() + body, uno::io::crc32(log.data(), body));
}

void reseal_records(std::vector<std::uint8_t>& log) {
  if (log.size() < uno::io::kMinHeaderBytes) return;
  std::size_t offset = uno::fuzz::read_u32(log.data() + uno::io::kHeaderBytesOffset);
  while (offset + uno::io::kRecordOverheadBytes <= log.size()) {
    const std::size_t payload = uno::fuzz::read_u32(log.data() + offset + uno::io::kRecordPayloadSizeOffset);
    const std::size_t body = uno::io::kRecordHeaderBytes + payload;
    if (body + uno::io::kCrcBytes > log.size() - offset) return;
    uno::fuzz::write_u32(log.data() + offset + body, uno::io::crc32(log.data() + offset, body));
    offset += body + uno::io::kCrcBytes;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::vector<std::uint8_t> log(data + 1, data + size);
  if ((data[0] & kResealHeader) != 0) reseal_header(log);
  if ((data[0] & kResealRecords) != 0) reseal_records(log);
  const std::string path = uno::fuzz::input_file("replay.unolog", log.data(), log.size());
  (void)uno::io::looks_like_unolog(path);
  auto reader = uno::io::UnologReader::open(path);
  if (!reader) return 0;
  (void)(*reader)->frame_count();
  (void)(*reader)->describe();
  for (int i = 0; i < kMaxRecordsRead; ++i) {
    auto frame = (*reader)->next();
    if (!frame || !frame->has_value()) break;
  }
  return 0;
}
