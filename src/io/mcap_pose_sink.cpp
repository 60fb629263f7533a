#include "io/mcap_pose_sink.hpp"

#include <cstdio>
#include <span>

namespace uno::io {
namespace {

// The subset of Foxglove's foxglove.PoseInFrame schema uno fills.
constexpr const char* kPoseInFrameSchema =
    R"({"title":"foxglove.PoseInFrame","type":"object","properties":{)"
    R"("timestamp":{"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}},)"
    R"("frame_id":{"type":"string"},)"
    R"("pose":{"type":"object","properties":{)"
    R"("position":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}},)"
    R"("orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},)"
    R"("z":{"type":"number"},"w":{"type":"number"}}}}}}})";

constexpr const char* kStateSchema =
    R"({"title":"uno.TrackingState","type":"object","properties":{"index":{"type":"integer"},)"
    R"("state":{"type":"string","enum":["none","initialising","tracking","recovered"]},"keyframe":{"type":"boolean"}}})";

Status put(McapWriter& writer, std::uint16_t channel, std::uint64_t log_time_ns, const char* text, int length) {
  if (length < 0 || static_cast<std::size_t>(length) >= McapWriter::kMaxMessageBytes) {
    return runtime_error("MCAP message too long");
  }
  return writer.write(channel, log_time_ns,
                      std::span(reinterpret_cast<const std::uint8_t*>(text), static_cast<std::size_t>(length)));
}

}  // namespace

bool is_mcap_path(const std::string& path) { return path.size() > 5 && path.compare(path.size() - 5, 5, ".mcap") == 0; }

Result<std::unique_ptr<McapPoseSink>> McapPoseSink::open(const std::string& path) {
  auto writer = McapWriter::open(path);
  if (!writer) return writer.error();
  std::unique_ptr<McapPoseSink> sink(new McapPoseSink(std::move(*writer)));
  auto pose_schema = sink->writer_->add_schema("foxglove.PoseInFrame", "jsonschema", kPoseInFrameSchema);
  if (!pose_schema) return pose_schema.error();
  auto state_schema = sink->writer_->add_schema("uno.TrackingState", "jsonschema", kStateSchema);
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
  int n = std::snprintf(text, sizeof text, R"({"index":%llu,"state":"%s","keyframe":%s})",
                        static_cast<unsigned long long>(e.index), to_string(e.state), e.keyframe ? "true" : "false");
  UNO_TRY(put(*writer_, state_channel_, log_time_ns, text, n));
  if (!e.has_pose()) return ok_status();
  const Vec3& t = e.T_world_cam.translation();
  const Quat q = e.T_world_cam.quaternion();
  n = std::snprintf(text, sizeof text,
                    R"({"timestamp":{"sec":%llu,"nsec":%llu},"frame_id":"world","pose":{"position":{"x":%.9g,"y":%.9g,)"
                    R"("z":%.9g},"orientation":{"x":%.9g,"y":%.9g,"z":%.9g,"w":%.9g}}})",
                    static_cast<unsigned long long>(log_time_ns / 1'000'000'000),
                    static_cast<unsigned long long>(log_time_ns % 1'000'000'000), t.x(), t.y(), t.z(), q.x(), q.y(),
                    q.z(), q.w());
  return put(*writer_, pose_channel_, log_time_ns, text, n);
}

Status McapPoseSink::flush() { return writer_->close(); }

}  // namespace uno::io
