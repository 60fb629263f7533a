#include "dataset/rosbag_source.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>

#include "dataset/ros_camera_info.hpp"
#include "dataset/rosbag_records.hpp"

namespace uno::dataset {
namespace {

// The longest record header uno reads whole (a connection's, outside its data).
constexpr std::uint32_t kMaxRecordHeaderBytes = 1 << 16;
// A chunk's records (rosbag's default chunk is 768 KiB; one raw image may exceed it).
constexpr std::uint32_t kMaxChunkBytes = 256u << 20;

struct RecordAt {
  std::vector<std::uint8_t> header;
  std::uint64_t data_offset = 0;
  std::uint32_t data_bytes = 0;
  std::uint64_t end = 0;
};

std::string at_byte(const std::string& path, std::uint64_t offset) {
  return path + ": record at byte " + std::to_string(offset);
}

bool read_exact(std::FILE* file, std::uint64_t offset, void* out, std::size_t bytes) {
  return ::fseeko(file, static_cast<off_t>(offset), SEEK_SET) == 0 && std::fread(out, 1, bytes, file) == bytes;
}

// The record at offset: its header read, its data located; kInput if it runs past the file.
Result<RecordAt> read_record(std::FILE* file, const std::string& path, std::uint64_t offset, std::uint64_t file_bytes) {
  std::uint8_t length[4];
  if (offset + 4 > file_bytes || !read_exact(file, offset, length, 4)) {
    return input_error(at_byte(path, offset) + ": truncated (the file ends at byte " + std::to_string(file_bytes) +
                       ")");
  }
  RecordAt record;
  const std::uint32_t header_bytes = read_u32le(length);
  if (header_bytes > kMaxRecordHeaderBytes || offset + 8 + header_bytes > file_bytes) {
    return input_error(at_byte(path, offset) + ": header length " + std::to_string(header_bytes) +
                       " runs past the file (truncated or corrupt)");
  }
  record.header.resize(header_bytes);
  if (!read_exact(file, offset + 4, record.header.data(), header_bytes) || std::fread(length, 1, 4, file) != 4) {
    return input_error(at_byte(path, offset) + ": cannot read its header");
  }
  record.data_bytes = read_u32le(length);
  record.data_offset = offset + 8 + header_bytes;
  record.end = record.data_offset + record.data_bytes;
  if (record.end > file_bytes) {
    return input_error(at_byte(path, offset) + ": data runs past the end of the file at byte " +
                       std::to_string(file_bytes) + " (truncated)");
  }
  if (!RosbagFields(record.header).well_formed() || !RosbagFields(record.header).op()) {
    return input_error(at_byte(path, offset) + ": malformed header (corrupt)");
  }
  return record;
}

Result<std::uint64_t> file_size(std::FILE* file, const std::string& path) {
  if (::fseeko(file, 0, SEEK_END) != 0) return input_error(path + ": cannot seek");
  return static_cast<std::uint64_t>(::ftello(file));
}

}  // namespace

bool looks_like_rosbag(const std::string& path) {
  if (std::filesystem::path(path).extension() == ".bag") return true;
  std::FILE* file = std::fopen(path.c_str(), "rb");
  if (file == nullptr) return false;
  char magic[13] = {};
  const bool is_bag = std::fread(magic, 1, sizeof magic, file) == sizeof magic &&
                      std::string_view(magic, sizeof magic) == kRosbagMagic;
  std::fclose(file);
  return is_bag;
}

RosbagSource::RosbagSource(io::CFile file, std::string path) : file_(std::move(file)), path_(std::move(path)) {}

Result<std::unique_ptr<RosbagSource>> RosbagSource::open(const std::string& path, const std::string& image_topic) {
  auto file = io::open_for_reading(path);
  if (!file) return file.error();
  std::unique_ptr<RosbagSource> bag(new RosbagSource(std::move(*file), path));
  std::FILE* f = bag->file_.get();
  auto bytes = file_size(f, path);
  if (!bytes) return bytes.error();
  char magic[13] = {};
  if (!read_exact(f, 0, magic, sizeof magic) || std::string_view(magic, sizeof magic) != kRosbagMagic) {
    return input_error(path + ": not a ROS bag of format 2.0 (no '#ROSBAG V2.0' at its start)");
  }
  bag->file_bytes_ = *bytes;
  UNO_TRY(bag->read_index(*bytes, image_topic));
  // The first image's size, then back to the start.
  auto first = bag->next();
  if (!first) return first.error();
  if (!*first) return input_error(path + ": topic " + bag->topic_ + " has no message");
  bag->first_width_ = (*first)->image.width;
  bag->first_height_ = (*first)->image.height;
  bag->chunk_index_ = 0;
  bag->chunk_loaded_ = false;
  bag->next_index_ = 0;
  bag->last_t_ns_ = 0;
  return bag;
}

Status RosbagSource::read_index(std::uint64_t file_bytes, const std::string& image_topic) {
  std::FILE* f = file_.get();
  auto header = read_record(f, path_, kRosbagMagic.size(), file_bytes);
  if (!header) return header.error();
  const RosbagFields fields(header->header);
  const auto index_pos = fields.u64("index_pos");
  if (fields.op() != static_cast<std::uint8_t>(RosbagOp::kBagHeader) || !index_pos) {
    return input_error(path_ + ": no bag header record after the magic (corrupt)");
  }
  if (*index_pos == 0 || *index_pos >= file_bytes) {
    return input_error(path_ + ": the bag has no index (index_pos " + std::to_string(*index_pos) + ", " +
                       std::to_string(file_bytes) +
                       " bytes): it was cut short or never closed; `rosbag reindex` "
                       "rebuilds the index");
  }
  std::map<std::uint32_t, std::pair<std::string, std::string>> topics;  // connection -> topic, type
  std::vector<std::pair<std::uint64_t, std::vector<std::uint8_t>>> chunk_infos;
  for (std::uint64_t at = *index_pos; at < file_bytes;) {
    auto record = read_record(f, path_, at, file_bytes);
    if (!record) return record.error();
    const RosbagFields r(record->header);
    std::vector<std::uint8_t> data(record->data_bytes);
    if (!read_exact(f, record->data_offset, data.data(), data.size()))
      return input_error(at_byte(path_, at) + ": unreadable");
    if (r.op() == static_cast<std::uint8_t>(RosbagOp::kConnection)) {
      const auto conn = r.u32("conn");
      const auto topic = r.text("topic");
      const auto type = RosbagFields(data).text("type");
      if (!conn || !topic || !type) return input_error(at_byte(path_, at) + ": connection without conn, topic or type");
      topics[*conn] = {std::string(*topic), std::string(*type)};
    } else if (r.op() == static_cast<std::uint8_t>(RosbagOp::kChunkInfo)) {
      const auto chunk_pos = r.u64("chunk_pos");
      if (!chunk_pos || data.size() % 8 != 0) return input_error(at_byte(path_, at) + ": malformed chunk info");
      chunk_infos.emplace_back(*chunk_pos, std::move(data));
    } else {
      return input_error(at_byte(path_, at) + ": unexpected record op " + std::to_string(*r.op()) + " in the index");
    }
    at = record->end;
  }
  // The topic: as named, or the only image topic.
  std::string listing;
  std::vector<std::string> image_topics;
  std::vector<std::pair<std::uint32_t, std::string>> info_topics;  // connection, topic
  for (const auto& [conn, tt] : topics) {
    if (tt.second == kRosCameraInfoType) info_topics.emplace_back(conn, tt.first);
    if (listing.find("\n  " + tt.first + " ") == std::string::npos)
      listing += "\n  " + tt.first + " (" + tt.second + ")";
    const bool image = tt.second == kRosImageType || tt.second == kRosCompressedImageType;
    if (image && std::find(image_topics.begin(), image_topics.end(), tt.first) == image_topics.end()) {
      image_topics.push_back(tt.first);
    }
  }
  if (image_topic.empty() && image_topics.size() != 1) {
    return usage_error(path_ +
                       (image_topics.empty() ? ": no sensor_msgs/Image or CompressedImage topic; its topics:"
                                             : ": several image topics, choose one with --image-topic:") +
                       listing);
  }
  topic_ = image_topic.empty() ? image_topics[0] : image_topic;
  for (const auto& [conn, tt] : topics) {
    if (tt.first != topic_) continue;
    connections_.push_back(conn);
    type_ = tt.second;
  }
  if (connections_.empty()) return usage_error(path_ + ": no topic " + topic_ + "; its topics:" + listing);
  if (type_ != kRosImageType && type_ != kRosCompressedImageType) {
    return usage_error(path_ + ": topic " + topic_ + " is " + type_ + ", not sensor_msgs/Image or CompressedImage");
  }
  image_type_ = type_ == kRosImageType ? RosImageType::kImage : RosImageType::kCompressedImage;
  pick_camera_info(info_topics);
  std::vector<std::uint64_t> positions;
  std::sort(chunk_infos.begin(), chunk_infos.end());
  const auto holds = [](const std::vector<std::uint32_t>& of, std::uint32_t conn) {
    return std::find(of.begin(), of.end(), conn) != of.end();
  };
  for (const auto& [pos, counts] : chunk_infos) {
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < counts.size(); i += 8) {
      const std::uint32_t conn = read_u32le(counts.data() + i);
      if (holds(connections_, conn)) n += read_u32le(counts.data() + i + 4);
      if (camera_info_chunk_ == 0 && holds(camera_info_connections_, conn)) camera_info_chunk_ = pos;
    }
    if (n > 0) positions.push_back(pos);
    frames_ += n;
  }
  return read_chunks(positions, file_bytes);
}

// Each chunk's header: uncompressed, and its size for the one buffer.
Status RosbagSource::read_chunks(const std::vector<std::uint64_t>& positions, std::uint64_t file_bytes) {
  std::uint32_t largest = 0;
  for (const std::uint64_t pos : positions) {
    auto record = read_record(file_.get(), path_, pos, file_bytes);
    if (!record) return record.error();
    const RosbagFields r(record->header);
    if (r.op() != static_cast<std::uint8_t>(RosbagOp::kChunk))
      return input_error(at_byte(path_, pos) + ": not a chunk (corrupt index)");
    const auto compression = r.text("compression");
    if (!compression || *compression != "none") {
      return input_error(path_ + ": its chunks are compressed (" + std::string(compression.value_or("?")) +
                         "); uno reads uncompressed bags: `rosbag decompress " + path_ + "` first");
    }
    if (record->data_bytes > kMaxChunkBytes) return input_error(at_byte(path_, pos) + ": chunk over 256 MiB");
    chunks_.push_back({record->data_offset, record->data_bytes});
    largest = std::max(largest, record->data_bytes);
  }
  chunk_.resize(largest);
  return ok_status();
}

// The image topic's sibling (/cam0/image_raw: /cam0/camera_info), else the bag's only CameraInfo topic.
void RosbagSource::pick_camera_info(const std::vector<std::pair<std::uint32_t, std::string>>& info_topics) {
  const std::string sibling = topic_.substr(0, topic_.rfind('/') + 1) + "camera_info";
  std::string only;
  bool several = false;
  for (const auto& [conn, topic] : info_topics) {
    if (topic == sibling) camera_info_topic_ = sibling;
    several = several || (!only.empty() && topic != only);
    only = topic;
  }
  if (camera_info_topic_.empty() && !several) camera_info_topic_ = only;
  for (const auto& [conn, topic] : info_topics) {
    if (topic == camera_info_topic_) camera_info_connections_.push_back(conn);
  }
}

Result<std::optional<CameraIntrinsics>> RosbagSource::camera_info() const {
  if (camera_info_topic_.empty()) return std::optional<CameraIntrinsics>{};
  const std::string where = path_ + ": topic " + camera_info_topic_;
  if (camera_info_chunk_ == 0) return input_error(where + " has no message");
  auto chunk = read_record(file_.get(), path_, camera_info_chunk_, file_bytes_);
  if (!chunk) return chunk.error();
  const RosbagFields r(chunk->header);
  const auto compression = r.text("compression");
  if (r.op() != static_cast<std::uint8_t>(RosbagOp::kChunk) || !compression || *compression != "none") {
    return input_error(where + ": its chunk is not an uncompressed chunk (`rosbag decompress` the bag first)");
  }
  std::vector<std::uint8_t> data(chunk->data_bytes);
  if (!read_exact(file_.get(), chunk->data_offset, data.data(), data.size())) {
    return input_error(at_byte(path_, camera_info_chunk_) + ": unreadable (truncated)");
  }
  for (std::size_t at = 0; at < data.size();) {
    const auto record = parse_rosbag_record(std::span(data.data() + at, data.size() - at));
    if (!record) break;
    at += record->bytes;
    const RosbagFields fields(record->header);
    const auto conn = fields.u32("conn");
    if (fields.op() != static_cast<std::uint8_t>(RosbagOp::kMessageData) || !conn ||
        std::find(camera_info_connections_.begin(), camera_info_connections_.end(), *conn) ==
            camera_info_connections_.end()) {
      continue;
    }
    auto intrinsics = decode_ros_camera_info(record->data, where);
    if (!intrinsics) return intrinsics.error();
    return std::optional<CameraIntrinsics>(*intrinsics);
  }
  return input_error(where + ": no message in the chunk its index names (corrupt)");
}

Status RosbagSource::use_calibration(const Camera& camera) {
  if (camera.width() != first_width_ || camera.height() != first_height_) {
    return input_error("calibration is for " + std::to_string(camera.width()) + "x" + std::to_string(camera.height()) +
                       " images, the bag's " + topic_ + " has " + std::to_string(first_width_) + "x" +
                       std::to_string(first_height_));
  }
  camera_.emplace(camera);
  return ok_status();
}

std::string RosbagSource::describe() const {
  return "ROS bag " + path_ + ", topic " + topic_ + " (" + type_ + "), " + std::to_string(frames_) + " images";
}

Result<bool> RosbagSource::load_next_chunk() {
  if (chunk_index_ == chunks_.size()) return false;
  const Chunk& chunk = chunks_[chunk_index_++];
  if (!read_exact(file_.get(), chunk.data_offset, chunk_.data(), chunk.data_bytes)) {
    return input_error(path_ + ": chunk at byte " + std::to_string(chunk.data_offset) + ": unreadable (truncated)");
  }
  chunk_bytes_ = chunk.data_bytes;
  chunk_at_ = 0;
  chunk_loaded_ = true;
  return true;
}

Result<std::optional<Frame>> RosbagSource::next() {
  if (failure_) return *failure_;
  auto frame = next_message();
  if (!frame) failure_ = frame.error();
  return frame;
}

Result<std::optional<Frame>> RosbagSource::next_message() {
  for (;;) {
    if (!chunk_loaded_ || chunk_at_ == chunk_bytes_) {
      auto loaded = load_next_chunk();
      if (!loaded) return loaded.error();
      if (!*loaded) return std::optional<Frame>{};
    }
    const auto record = parse_rosbag_record(std::span(chunk_.data() + chunk_at_, chunk_bytes_ - chunk_at_));
    const RosbagFields fields = record ? RosbagFields(record->header) : RosbagFields(std::span<const std::uint8_t>{});
    if (!record || !fields.well_formed() || !fields.op()) {
      return input_error(path_ + ": chunk " + std::to_string(chunk_index_ - 1) + ", offset " +
                         std::to_string(chunk_at_) + ": malformed record (corrupt)");
    }
    chunk_at_ += record->bytes;
    const auto conn = fields.u32("conn");
    if (fields.op() != static_cast<std::uint8_t>(RosbagOp::kMessageData) || !conn ||
        std::find(connections_.begin(), connections_.end(), *conn) == connections_.end()) {
      continue;
    }
    TimeNs t_ns = 0;
    UNO_TRY(decode_ros_image(image_type_, record->data, path_, next_index_, &image_, &t_ns));
    if (t_ns == 0) t_ns = fields.time_ns("time").value_or(0);
    if (next_index_ > 0 && t_ns <= last_t_ns_) {
      return input_error(path_ + ": image message " + std::to_string(next_index_) +
                         " is not later than the one before");
    }
    if (camera_ && (image_.width() != camera_->width() || image_.height() != camera_->height())) {
      return input_error(path_ + ": image message " + std::to_string(next_index_) + " is " +
                         std::to_string(image_.width()) + "x" + std::to_string(image_.height()) +
                         ", not the calibrated size");
    }
    last_t_ns_ = t_ns;
    return std::optional<Frame>(Frame{next_index_++, t_ns, image_.view()});
  }
}

}  // namespace uno::dataset
