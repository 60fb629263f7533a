// McapPoseSink: `uno run --out RUN.mcap`. Two channels in an MCAP file
// (io/mcap_writer.hpp) that Foxglove opens: /uno/pose, the camera's pose in
// the world as foxglove.PoseInFrame (JSON; frame "world", uno's first
// camera), for frames with a pose; /uno/state, every frame's index,
// tracking state and keyframe flag. Messages are formatted into a fixed
// buffer: no allocation per frame.
#pragma once

#include <memory>
#include <string>

#include "io/mcap_writer.hpp"
#include "uno/pose_sink.hpp"

namespace uno::io {

class McapPoseSink final : public PoseSink {
 public:
  static Result<std::unique_ptr<McapPoseSink>> open(const std::string& path);
  Status write(const PoseEstimate& estimate) override;
  // Ends the file (summary, footer): after flush() nothing more is written.
  Status flush() override;

 private:
  explicit McapPoseSink(std::unique_ptr<McapWriter> writer) : writer_(std::move(writer)) {}
  std::unique_ptr<McapWriter> writer_;
  std::uint16_t pose_channel_ = 0, state_channel_ = 0;
};

// True for a path that names an MCAP file (".mcap").
bool is_mcap_path(const std::string& path);

}  // namespace uno::io
