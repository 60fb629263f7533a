#include "io/mcap_pose_sink.hpp"

#include <cstdio>
#include <span>

#include "io/foxglove_json.hpp"

namespace uno::io {
namespace {

Status put(McapWriter& writer, std::uint16_t channel, std::uint64_t log_time_ns, const char* text, std::size_t length) {
  if (length == 0 || length >= McapWriter::kMaxMessageBytes) {
    return runtime_error("MCAP message too long");
  }
  return writer.write(channel, log_time_ns, std::span(reinterpret_cast<const std::uint8_t*>(text), length));
}

}  // namespace

bool is_mcap_path(const std::string& path) { return path.size() > 5 && path.compare(path.size() - 5, 5, ".mcap") == 0; }

Result<std::unique_ptr<McapPoseSink>> McapPoseSink::open(const std::string& path) {
  auto writer = McapWriter::open(path);
  if (!writer) return writer.error();
  std::unique_ptr<McapPoseSink> sink(new McapPoseSink(std::move(*writer)));
  auto pose_schema = sink->writer_->add_schema("foxglove.PoseInFrame", "jsonschema", kPoseInFrameSchema);
  if (!pose_schema) return pose_schema.error();
  auto state_schema = sink->writer_->add_schema("uno.TrackingState", "jsonschema", kTrackingStateSchema);
  if (!state_schema) return state_schema.error();
  auto pose = sink->writer_->add_channel(*pose_schema, "/uno/pose", "json");
  if (!pose) return pose.error();
  auto state = sink->writer_->add_channel(*state_schema, "/uno/state", "json");
  if (!state) return state.error();
  sink->pose_channel_ = *pose;
  sink->state_channel_ = *state;
  return sink;
}

Status McapPoseSink::write(const PoseEstimate& e) {
  const auto log_time_ns = static_cast<std::uint64_t>(e.t_ns < 0 ? 0 : e.t_ns);
  char text[768];
  UNO_TRY(put(*writer_, state_channel_, log_time_ns, text, format_tracking_state(e, text, sizeof text)));
  if (!e.has_pose()) return ok_status();
  return put(*writer_, pose_channel_, log_time_ns, text, format_pose_in_frame(e, text, sizeof text));
}

Status McapPoseSink::flush() { return writer_->close(); }

}  // namespace uno::io
