#include "io/foxglove_json.hpp"

#include <cstdio>

namespace uno::io {
namespace {

#define UNO_FOXGLOVE_TIME \
  R"("timestamp":{"type":"object","properties":{"sec":{"type":"integer"},"nsec":{"type":"integer"}}},)"
#define UNO_FOXGLOVE_POSE                                                                                             \
  R"({"type":"object","properties":{)"                                                                                \
  R"("position":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}},)" \
  R"("orientation":{"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},)"                      \
  R"("z":{"type":"number"},"w":{"type":"number"}}}}})"

std::size_t finish(int n, std::size_t capacity) {
  return n > 0 && static_cast<std::size_t>(n) < capacity ? static_cast<std::size_t>(n) : 0;
}

std::uint64_t stamp_ns(TimeNs t_ns) { return static_cast<std::uint64_t>(t_ns < 0 ? 0 : t_ns); }

// One pose object, as in foxglove.Pose.
int format_pose(const SE3& T_world_cam, char* out, std::size_t capacity) {
  const Vec3& t = T_world_cam.translation();
  const Quat q = T_world_cam.quaternion();
  return std::snprintf(
      out, capacity, R"({"position":{"x":%.9g,"y":%.9g,"z":%.9g},"orientation":{"x":%.9g,"y":%.9g,"z":%.9g,"w":%.9g}})",
      t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
}

}  // namespace

const std::string_view kPoseInFrameSchema =
    R"({"title":"foxglove.PoseInFrame","type":"object","properties":{)" UNO_FOXGLOVE_TIME
    R"("frame_id":{"type":"string"},"pose":)" UNO_FOXGLOVE_POSE "}}";

const std::string_view kPosesInFrameSchema =
    R"({"title":"foxglove.PosesInFrame","type":"object","properties":{)" UNO_FOXGLOVE_TIME
    R"("frame_id":{"type":"string"},"poses":{"type":"array","items":)" UNO_FOXGLOVE_POSE "}}}";

const std::string_view kTrackingStateSchema =
    R"({"title":"uno.TrackingState","type":"object","properties":{"index":{"type":"integer"},)"
    R"("state":{"type":"string","enum":["none","initialising","tracking","recovered"]},"keyframe":{"type":"boolean"}}})";

#undef UNO_FOXGLOVE_TIME
#undef UNO_FOXGLOVE_POSE

std::size_t format_pose_in_frame(const PoseEstimate& e, char* out, std::size_t capacity) {
  const std::uint64_t t_ns = stamp_ns(e.t_ns);
  const int head = std::snprintf(out, capacity, R"({"timestamp":{"sec":%llu,"nsec":%llu},"frame_id":"world","pose":)",
                                 static_cast<unsigned long long>(t_ns / 1'000'000'000),
                                 static_cast<unsigned long long>(t_ns % 1'000'000'000));
  if (head <= 0 || static_cast<std::size_t>(head) >= capacity) return 0;
  const int pose = format_pose(e.T_world_cam, out + head, capacity - static_cast<std::size_t>(head));
  if (pose <= 0 || static_cast<std::size_t>(head + pose) + 1 >= capacity) return 0;
  out[head + pose] = '}';
  out[head + pose + 1] = '\0';
  return static_cast<std::size_t>(head + pose + 1);
}

std::size_t format_tracking_state(const PoseEstimate& e, char* out, std::size_t capacity) {
  return finish(std::snprintf(out, capacity, R"({"index":%llu,"state":"%s","keyframe":%s})",
                              static_cast<unsigned long long>(e.index), to_string(e.state),
                              e.keyframe ? "true" : "false"),
                capacity);
}

std::size_t format_poses_in_frame(std::span<const TimedPose> poses, char* out, std::size_t capacity) {
  const std::uint64_t t_ns = poses.empty() ? 0 : stamp_ns(poses.back().t_ns);
  int n = std::snprintf(out, capacity, R"({"timestamp":{"sec":%llu,"nsec":%llu},"frame_id":"world","poses":[)",
                        static_cast<unsigned long long>(t_ns / 1'000'000'000),
                        static_cast<unsigned long long>(t_ns % 1'000'000'000));
  if (n <= 0) return 0;
  std::size_t at = static_cast<std::size_t>(n);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    if (at + 2 >= capacity) return 0;
    if (i > 0) out[at++] = ',';
    n = format_pose(poses[i].T_world_cam, out + at, capacity - at);
    if (n <= 0 || at + static_cast<std::size_t>(n) >= capacity) return 0;
    at += static_cast<std::size_t>(n);
  }
  if (at + 3 > capacity) return 0;
  out[at++] = ']';
  out[at++] = '}';
  out[at] = '\0';
  return at;
}

}  // namespace uno::io
