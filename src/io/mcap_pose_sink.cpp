#include "io/mcap_pose_sink.hpp"

#include <chrono>
#include <cstdio>

#include "io/foxglove_json.hpp"

namespace uno::io {
namespace {

constexpr std::size_t kTextBytes = 768;  // a pose or state text (~200 characters)

constexpr TimeNs ns_of(std::chrono::milliseconds period) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(period).count();
}

std::uint64_t stamp_ns(TimeNs t_ns) { return static_cast<std::uint64_t>(t_ns < 0 ? 0 : t_ns); }

}  // namespace

bool is_mcap_path(const std::string& path) { return path.size() > 5 && path.compare(path.size() - 5, 5, ".mcap") == 0; }

McapPoseSink::McapPoseSink(std::unique_ptr<McapWriter> writer, const CameraIntrinsics& camera)
    : writer_(std::move(writer)), encoder_(camera), path_text_(kPathTextBytes) {
  frames_.for_each_slot([&camera](LiveFrame& slot) { slot.configure(camera.width, camera.height); });
}

// One schema per channel, both in the table's order: a channel's id is its FoxgloveChannel value.
Result<std::unique_ptr<McapPoseSink>> McapPoseSink::open(const std::string& path, const CameraIntrinsics& camera) {
  auto writer = McapWriter::open(path);
  if (!writer) return writer.error();
  std::unique_ptr<McapPoseSink> sink(new McapPoseSink(std::move(*writer), camera));
  for (const FoxgloveChannelSpec& c : foxglove_channels()) {
    auto schema = sink->writer_->add_schema(c.schema_name, "jsonschema", c.schema);
    if (!schema) return schema.error();
    auto channel = sink->writer_->add_channel(*schema, c.topic, "json");
    if (!channel) return channel.error();
    if (*channel != static_cast<std::uint16_t>(c.id)) return runtime_error(path + ": channel ids out of order");
  }
  return sink;
}

Status McapPoseSink::put(FoxgloveChannel channel, std::uint64_t log_time_ns, std::span<const char> text) {
  if (text.empty() || text.size() > McapWriter::kMaxMessageBytes) return runtime_error("MCAP message too long");
  return writer_->write(static_cast<std::uint16_t>(channel), log_time_ns,
                        std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
}

void McapPoseSink::offer_frame(const Frame& frame, const Odometry& odometry) {
  if (frame_offered_ && frame.t_ns < next_frame_t_ns_) return;
  LiveFrame* slot = frames_.claim_free();
  if (slot == nullptr) {
    deferred_.fetch_add(1, std::memory_order_relaxed);
    return;
  }
  // A frame of another size than the camera's (not expected): the slot goes
  // back marked empty (no frames), skipped by write_frames().
  if (!slot->capture(frame, odometry)) slot->frames = 0;
  frames_.publish();
  frame_offered_ = true;
  next_frame_t_ns_ = frame.t_ns + ns_of(kLiveImagePeriod);
}

Status McapPoseSink::write_frames() {
  while (const LiveFrame* frame = frames_.take()) {
    const bool copied = frame->frames > 0;
    if (copied) encoder_.encode(*frame);
    frames_.release();
    if (!copied) continue;
    for (const EncodedMessage* m :
         {&encoder_.image(), &encoder_.features(), &encoder_.calibration(), &encoder_.stages()}) {
      if (m->bytes == 0) return runtime_error("MCAP: a frame's message did not fit its buffer");
    }
    UNO_TRY(put(FoxgloveChannel::kImage, encoder_.image().t_ns, encoder_.image().view()));
    UNO_TRY(put(FoxgloveChannel::kFeatures, encoder_.features().t_ns, encoder_.features().view()));
    UNO_TRY(put(FoxgloveChannel::kCalibration, encoder_.calibration().t_ns, encoder_.calibration().view()));
    UNO_TRY(put(FoxgloveChannel::kStages, encoder_.stages().t_ns, encoder_.stages().view()));
    ++images_;
  }
  return ok_status();
}

Status McapPoseSink::write_path() {
  const auto poses = path_.poses();
  if (poses.empty() || path_.version() == path_version_written_) return ok_status();
  path_version_written_ = path_.version();
  const std::size_t n = format_poses_in_frame(poses, path_text_.data(), path_text_.size());
  return put(FoxgloveChannel::kPath, stamp_ns(poses.back().t_ns), {path_text_.data(), n});
}

Status McapPoseSink::write(const PoseEstimate& e) {
  UNO_TRY(write_frames());
  const std::uint64_t log_time_ns = stamp_ns(e.t_ns);
  char text[kTextBytes];
  UNO_TRY(put(FoxgloveChannel::kState, log_time_ns, {text, format_tracking_state(e, text, sizeof text)}));
  if (!e.has_pose()) return ok_status();
  UNO_TRY(put(FoxgloveChannel::kPose, log_time_ns, {text, format_pose_in_frame(e, text, sizeof text)}));
  path_.push({e.t_ns, e.T_world_cam});
  if (e.t_ns < next_path_t_ns_) return ok_status();
  next_path_t_ns_ = e.t_ns + ns_of(kPathPeriod);
  return write_path();
}

// One formatted line, then one string: the same heap calls for any run (the allocation test compares runs).
std::string McapPoseSink::summary() const {
  char line[160];
  std::snprintf(line, sizeof line, "%llu images, %llu frame copies deferred (the output stage behind)",
                static_cast<unsigned long long>(images_), static_cast<unsigned long long>(frames_deferred()));
  return line;
}

Status McapPoseSink::flush() {
  UNO_TRY(write_frames());
  UNO_TRY(write_path());
  return writer_->close();
}

}  // namespace uno::io
