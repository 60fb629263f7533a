#include "io/mcap_writer.hpp"

namespace uno::io {
namespace {

constexpr std::uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};

enum Opcode : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kStatistics = 0x0B,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// A message record without its data: opcode, length, channel, sequence, two times.
constexpr std::size_t kMessageRecordBytes = 1 + 8 + 2 + 4 + 8 + 8;

// Little-endian appends (MCAP's byte order); the vectors' capacity is
// reserved at open, so on the message path these never allocate.
void put_u8(std::vector<std::uint8_t>& out, std::uint8_t v) { out.push_back(v); }
void put_le(std::vector<std::uint8_t>& out, std::uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
}
void put_u16(std::vector<std::uint8_t>& out, std::uint16_t v) { put_le(out, v, 2); }
void put_u32(std::vector<std::uint8_t>& out, std::uint32_t v) { put_le(out, v, 4); }
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t v) { put_le(out, v, 8); }
void put_bytes(std::vector<std::uint8_t>& out, std::string_view s) { out.insert(out.end(), s.begin(), s.end()); }
void put_string(std::vector<std::uint8_t>& out, std::string_view s) {
  put_u32(out, static_cast<std::uint32_t>(s.size()));
  put_bytes(out, s);
}

// A record's opcode and a length placeholder; returns where the length goes.
std::size_t begin_record(std::vector<std::uint8_t>& out, Opcode opcode) {
  put_u8(out, opcode);
  const std::size_t at = out.size();
  put_u64(out, 0);
  return at;
}
void end_record(std::vector<std::uint8_t>& out, std::size_t length_at) {
  const std::uint64_t length = out.size() - length_at - 8;
  for (int i = 0; i < 8; ++i)
    out[length_at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(length >> (8 * i));
}

}  // namespace

Result<std::unique_ptr<McapWriter>> McapWriter::open(const std::string& path) {
  auto file = open_for_writing(path);
  if (!file) return file.error();
  std::unique_ptr<McapWriter> writer(new McapWriter(std::move(*file), path));
  writer->record_.assign(std::begin(kMagic), std::end(kMagic));
  const std::size_t at = begin_record(writer->record_, kHeader);
  put_string(writer->record_, "");  // profile: none (not ROS)
  put_string(writer->record_, "uno");
  end_record(writer->record_, at);
  UNO_TRY(writer->emit(writer->record_));
  return writer;
}

McapWriter::McapWriter(CFile file, std::string path) : file_(std::move(file)), path_(std::move(path)) {
  record_.reserve(64 * 1024);
  chunk_.reserve(kChunkBytes);
  for (auto& entries : chunk_entries_) entries.reserve(kChunkMessages);
  chunk_indexes_.reserve(kMaxChunkIndexes);
}

McapWriter::~McapWriter() { (void)close(); }

Status McapWriter::emit(std::span<const std::uint8_t> bytes) {
  if (bytes.empty()) return ok_status();
  if (std::fwrite(bytes.data(), 1, bytes.size(), file_.get()) != bytes.size()) {
    return runtime_error(path_ + ": write failed");
  }
  position_ += bytes.size();
  data_crc_.update(bytes.data(), bytes.size());
  return ok_status();
}

void McapWriter::append_schema(std::vector<std::uint8_t>& out, const Named& s) const {
  const std::size_t at = begin_record(out, kSchema);
  put_u16(out, s.id);
  put_string(out, s.name);
  put_string(out, s.encoding);
  put_string(out, s.data);
  end_record(out, at);
}

void McapWriter::append_channel(std::vector<std::uint8_t>& out, const Named& c) const {
  const std::size_t at = begin_record(out, kChannel);
  put_u16(out, c.id);
  put_u16(out, c.schema_id);
  put_string(out, c.name);
  put_string(out, c.encoding);
  put_u32(out, 0);  // metadata: empty map
  end_record(out, at);
}

Result<std::uint16_t> McapWriter::add_schema(std::string_view name, std::string_view encoding, std::string_view data) {
  if (messages_ > 0 || data.size() > record_.capacity() / 2)
    return usage_error(path_ + ": schema added too late or too large");
  schemas_.push_back({static_cast<std::uint16_t>(schemas_.size() + 1), 0, std::string(name), std::string(encoding),
                      std::string(data)});
  record_.clear();
  append_schema(record_, schemas_.back());
  UNO_TRY(emit(record_));
  return schemas_.back().id;
}

Result<std::uint16_t> McapWriter::add_channel(std::uint16_t schema_id, std::string_view topic,
                                              std::string_view encoding) {
  if (messages_ > 0 || channels_.size() >= kMaxChannels) return usage_error(path_ + ": too many channels");
  channels_.push_back(
      {static_cast<std::uint16_t>(channels_.size() + 1), schema_id, std::string(topic), std::string(encoding), {}});
  record_.clear();
  append_channel(record_, channels_.back());
  UNO_TRY(emit(record_));
  return channels_.back().id;
}

Status McapWriter::write(std::uint16_t channel_id, std::uint64_t log_time_ns, std::span<const std::uint8_t> data) {
  if (closed_ || channel_id == 0 || channel_id > channels_.size() || data.size() > kMaxMessageBytes) {
    return runtime_error(path_ + ": message on a closed file, an unknown channel, or too large");
  }
  if (chunk_.size() + kMessageRecordBytes + data.size() > kChunkBytes) UNO_TRY(flush_chunk());
  const std::size_t offset = chunk_.size();
  const std::size_t at = begin_record(chunk_, kMessage);
  put_u16(chunk_, channel_id);
  put_u32(chunk_, sequence_[channel_id]++);
  put_u64(chunk_, log_time_ns);
  put_u64(chunk_, log_time_ns);  // publish time: the same
  chunk_.insert(chunk_.end(), data.begin(), data.end());
  end_record(chunk_, at);
  chunk_entries_[channel_id].push_back({log_time_ns, offset});
  if (chunk_messages_ == 0 || log_time_ns < chunk_start_ns_) chunk_start_ns_ = log_time_ns;
  if (chunk_messages_ == 0 || log_time_ns > chunk_end_ns_) chunk_end_ns_ = log_time_ns;
  if (messages_ == 0 || log_time_ns < first_ns_) first_ns_ = log_time_ns;
  if (messages_ == 0 || log_time_ns > last_ns_) last_ns_ = log_time_ns;
  ++chunk_messages_;
  ++messages_;
  ++channel_counts_[channel_id];
  return chunk_messages_ >= kChunkMessages ? flush_chunk() : ok_status();
}

// The chunk record, then one message index per channel it holds, then
// fflush: a complete chunk is in the file before the next one starts.
Status McapWriter::flush_chunk() {
  if (chunk_messages_ == 0) return ok_status();
  ChunkIndex index;
  index.start_ns = chunk_start_ns_;
  index.end_ns = chunk_end_ns_;
  index.chunk_offset = position_;
  index.records_size = chunk_.size();
  record_.clear();
  put_u8(record_, kChunk);
  put_u64(record_, 8 + 8 + 8 + 4 + 4 + 8 + chunk_.size());
  put_u64(record_, chunk_start_ns_);
  put_u64(record_, chunk_end_ns_);
  put_u64(record_, chunk_.size());
  put_u32(record_, crc32(chunk_.data(), chunk_.size()));
  put_string(record_, "");  // no compression
  put_u64(record_, chunk_.size());
  UNO_TRY(emit(record_));
  UNO_TRY(emit(chunk_));
  index.chunk_length = position_ - index.chunk_offset;
  const std::uint64_t indexes_start = position_;
  for (std::size_t id = 1; id <= channels_.size(); ++id) {
    if (chunk_entries_[id].empty()) continue;
    record_.clear();
    const std::size_t at = begin_record(record_, kMessageIndex);
    put_u16(record_, static_cast<std::uint16_t>(id));
    put_u32(record_, static_cast<std::uint32_t>(chunk_entries_[id].size() * 16));
    for (const IndexEntry& e : chunk_entries_[id]) {
      put_u64(record_, e.log_time_ns);
      put_u64(record_, e.offset);
    }
    end_record(record_, at);
    index.index_offsets[id] = position_;
    UNO_TRY(emit(record_));
    chunk_entries_[id].clear();
  }
  index.index_length = position_ - indexes_start;
  if (std::fflush(file_.get()) != 0) return runtime_error(path_ + ": write failed");
  if (chunk_indexes_.size() < kMaxChunkIndexes) chunk_indexes_.push_back(index);
  chunk_.clear();
  chunk_messages_ = 0;
  ++chunks_;
  return ok_status();
}

Status McapWriter::close() {
  if (closed_) return ok_status();
  closed_ = true;
  UNO_TRY(flush_chunk());
  record_.clear();
  const std::size_t at = begin_record(record_, kDataEnd);
  put_u32(record_, data_crc_.value());
  end_record(record_, at);
  UNO_TRY(emit(record_));
  UNO_TRY(write_summary());
  return std::fflush(file_.get()) == 0 ? ok_status() : Status(runtime_error(path_ + ": write failed"));
}

void McapWriter::append_statistics(std::vector<std::uint8_t>& out) const {
  const std::size_t at = begin_record(out, kStatistics);
  put_u64(out, messages_);
  put_u16(out, static_cast<std::uint16_t>(schemas_.size()));
  put_u32(out, static_cast<std::uint32_t>(channels_.size()));
  put_u32(out, 0);  // attachments
  put_u32(out, 0);  // metadata
  put_u32(out, chunks_);
  put_u64(out, first_ns_);
  put_u64(out, last_ns_);
  put_u32(out, static_cast<std::uint32_t>(channels_.size() * 10));  // map<u16, u64> byte length
  for (const Named& c : channels_) {
    put_u16(out, c.id);
    put_u64(out, channel_counts_[c.id]);
  }
  end_record(out, at);
}

void McapWriter::append_chunk_index(std::vector<std::uint8_t>& out, const ChunkIndex& index) const {
  const std::size_t at = begin_record(out, kChunkIndex);
  put_u64(out, index.start_ns);
  put_u64(out, index.end_ns);
  put_u64(out, index.chunk_offset);
  put_u64(out, index.chunk_length);
  std::uint32_t pairs = 0;
  for (std::size_t id = 1; id <= channels_.size(); ++id) pairs += index.index_offsets[id] != 0 ? 1 : 0;
  put_u32(out, pairs * 10);  // map<u16, u64> byte length
  for (std::size_t id = 1; id <= channels_.size(); ++id) {
    if (index.index_offsets[id] == 0) continue;
    put_u16(out, static_cast<std::uint16_t>(id));
    put_u64(out, index.index_offsets[id]);
  }
  put_u64(out, index.index_length);
  put_string(out, "");               // no compression
  put_u64(out, index.records_size);  // compressed size: the same
  put_u64(out, index.records_size);
  end_record(out, at);
}

// The summary: one group per record kind, each group's place in a summary
// offset, and the footer, whose CRC covers the summary and the footer's own
// fields before it (the MCAP specification's summary_crc).
Status McapWriter::write_summary() {
  struct Group {
    Opcode opcode;
    std::uint64_t start = 0, length = 0;
  };
  std::array<Group, 4> groups{{{kSchema}, {kChannel}, {kStatistics}, {kChunkIndex}}};
  const std::uint64_t summary_start = position_;
  data_crc_ = Crc32();  // from here on: the summary's CRC
  const auto group = [&](Group& g, auto&& append_records) -> Status {
    g.start = position_;
    record_.clear();
    append_records();
    UNO_TRY(emit(record_));
    g.length = position_ - g.start;
    return ok_status();
  };
  UNO_TRY(group(groups[0], [&] {
    for (const Named& s : schemas_) append_schema(record_, s);
  }));
  UNO_TRY(group(groups[1], [&] {
    for (const Named& c : channels_) append_channel(record_, c);
  }));
  UNO_TRY(group(groups[2], [&] { append_statistics(record_); }));
  for (const ChunkIndex& index : chunk_indexes_) {
    Group one{kChunkIndex};
    UNO_TRY(group(one, [&] { append_chunk_index(record_, index); }));
    if (groups[3].start == 0) groups[3].start = one.start;
    groups[3].length += one.length;
  }
  const std::uint64_t summary_offset_start = position_;
  record_.clear();
  for (const Group& g : groups) {
    if (g.length == 0) continue;
    const std::size_t at = begin_record(record_, kSummaryOffset);
    put_u8(record_, g.opcode);
    put_u64(record_, g.start);
    put_u64(record_, g.length);
    end_record(record_, at);
  }
  put_u8(record_, kFooter);
  put_u64(record_, 8 + 8 + 4);
  put_u64(record_, summary_start);
  put_u64(record_, summary_offset_start);
  data_crc_.update(record_.data(), record_.size());
  put_u32(record_, data_crc_.value());
  record_.insert(record_.end(), std::begin(kMagic), std::end(kMagic));
  // Written directly: the CRC is already complete.
  if (std::fwrite(record_.data(), 1, record_.size(), file_.get()) != record_.size()) {
    return runtime_error(path_ + ": write failed");
  }
  position_ += record_.size();
  return ok_status();
}

}  // namespace uno::io
