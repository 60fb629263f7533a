// McapWriter: an MCAP file (mcap.dev: the container Foxglove opens), written
// as the run goes: magic and header first, the schemas and channels, then
// messages in uncompressed chunks, each CRC'd and followed by its message
// indexes; at close() the summary (schemas, channels, statistics, chunk
// indexes, summary offsets, with its CRC) and the footer.
//
// Why chunks of at most kChunkMessages and kChunkBytes: a chunk reaches the
// file (fflush) as soon as it is full, so a power loss costs at most the
// messages of the chunk being filled (under a second of a run); a reader
// streaming a file cut anywhere gets every complete chunk before the cut
// (tests/mcap). No compression: most payloads are short JSON texts, the
// images base64 that a general compressor would gain little on, and a
// board's CPU is better spent on the odometry.
//
// No allocation after open(): the chunk buffer, the message indexes and the
// chunk indexes are reserved there. Beyond kMaxChunkIndexes chunks (an hour at
// 30 Hz) the summary indexes the first ones only; the data stays readable by
// a streaming reader.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/c_file.hpp"
#include "io/crc32.hpp"
#include "uno/result.hpp"

namespace uno::io {

class McapWriter {
 public:
  static constexpr std::size_t kChunkMessages = 64;
  // A chunk is written before a message would take its records past this.
  static constexpr std::size_t kChunkBytes = 512 * 1024;
  // The largest message: the path (~200 kB) or an image (~103 kB).
  static constexpr std::size_t kMaxMessageBytes = 256 * 1024;
  static constexpr std::size_t kMaxChannels = 8;
  static constexpr std::size_t kMaxChunkIndexes = 4096;  // 262144 messages: over an hour at 30 Hz

  static Result<std::unique_ptr<McapWriter>> open(const std::string& path);
  ~McapWriter();
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // Before the first message. Ids count from 1.
  Result<std::uint16_t> add_schema(std::string_view name, std::string_view encoding, std::string_view data);
  Result<std::uint16_t> add_channel(std::uint16_t schema_id, std::string_view topic, std::string_view encoding);

  Status write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::span<const std::uint8_t> data);
  // The last chunk, the summary and the footer; idempotent.
  Status close();

 private:
  struct Named {
    std::uint16_t id = 0;
    std::uint16_t schema_id = 0;  // channels
    std::string name, encoding, data;
  };
  struct IndexEntry {
    std::uint64_t log_time_ns = 0;
    std::uint64_t offset = 0;  // in the chunk's records
  };
  struct ChunkIndex {
    std::uint64_t start_ns = 0, end_ns = 0, chunk_offset = 0, chunk_length = 0, index_length = 0, records_size = 0;
    std::array<std::uint64_t, kMaxChannels + 1> index_offsets{};  // by channel id, 0 = none
  };

  McapWriter(CFile file, std::string path);
  Status emit(std::span<const std::uint8_t> bytes);  // to the file, counted and CRC'd
  Status flush_chunk();
  Status write_summary();
  void append_schema(std::vector<std::uint8_t>& out, const Named& schema) const;
  void append_channel(std::vector<std::uint8_t>& out, const Named& channel) const;
  void append_statistics(std::vector<std::uint8_t>& out) const;
  void append_chunk_index(std::vector<std::uint8_t>& out, const ChunkIndex& index) const;

  CFile file_;
  std::string path_;
  bool closed_ = false;
  std::uint64_t position_ = 0;  // bytes written
  Crc32 data_crc_;
  std::vector<Named> schemas_, channels_;
  std::vector<std::uint8_t> record_;  // one record being built (summary, indexes)
  std::vector<std::uint8_t> chunk_;   // the current chunk's records
  std::array<std::vector<IndexEntry>, kMaxChannels + 1> chunk_entries_;
  std::size_t chunk_messages_ = 0;
  std::uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::vector<ChunkIndex> chunk_indexes_;
  std::array<std::uint64_t, kMaxChannels + 1> channel_counts_{};
  std::array<std::uint32_t, kMaxChannels + 1> sequence_{};
  std::uint64_t messages_ = 0, first_ns_ = 0, last_ns_ = 0;
  std::uint32_t chunks_ = 0;
};

}  // namespace uno::io
