// McapPoseSink: `uno run --out RUN.mcap`. The live view's channels
// (foxglove_channels.hpp: the same topics, schemas and JSON texts) in an
// MCAP file (mcap_writer.hpp) that Foxglove opens: /uno/pose and /uno/state
// for every frame, /uno/path at most once per kPathPeriod of capture time
// and at the end, and the image channels (/uno/image, /uno/features,
// /uno/camera_info, /uno/stages) at most once per kLiveImagePeriod of
// capture time.
//
// Threads: write() and flush() run where the pipeline's output stage runs
// (its own thread from --threads 3, the VO thread inline at --threads 1);
// offer_frame() runs on the VO thread. The VO thread only copies a frame
// (as for the live view: io/live_frame.hpp) into a free slot of a
// lock-free mailbox; the output stage encodes it (live_frame_encoder.hpp)
// and writes it, before the estimate that follows. A copy never overwrites
// a queued one: with every slot taken (the output stage behind) the VO
// thread tries again on the next frame, and the delay is counted. Every
// buffer is sized by open(): no allocation per frame.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "io/foxglove_channels.hpp"
#include "io/live_frame.hpp"
#include "io/live_frame_encoder.hpp"
#include "io/mcap_writer.hpp"
#include "io/path_store.hpp"
#include "pipeline/slot_mailbox.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame.hpp"
#include "uno/odometry.hpp"
#include "uno/pose_sink.hpp"

namespace uno::io {

// Frame copies between the VO thread and the output stage: one each side, two queued.
inline constexpr std::size_t kMcapFrameSlots = 4;

class McapPoseSink final : public PoseSink {
 public:
  // camera: the frames' (the frame copies' size, /uno/camera_info).
  static Result<std::unique_ptr<McapPoseSink>> open(const std::string& path, const CameraIntrinsics& camera);
  Status write(const PoseEstimate& estimate) override;
  // Writes the frame copies still queued and the final path, then ends the
  // file (summary, footer): after flush() nothing more is written.
  Status flush() override;
  // The VO thread, after odometry.process(frame): a copy for the image
  // channels when one is due; else returns at once. Never waits, locks,
  // allocates or makes a syscall.
  void offer_frame(const Frame& frame, const Odometry& odometry);
  // Frames whose copy was due but found no free slot (a later frame's was taken instead).
  std::uint64_t frames_deferred() const { return deferred_.load(std::memory_order_relaxed); }
  // Images written; read once the run is over.
  std::uint64_t images() const { return images_; }
  // "N images, M frame copies deferred (...)", for the run's summary.
  std::string summary() const;

 private:
  McapPoseSink(std::unique_ptr<McapWriter> writer, const CameraIntrinsics& camera);
  Status put(FoxgloveChannel channel, std::uint64_t log_time_ns, std::span<const char> text);
  Status write_frames();
  Status write_path();

  std::unique_ptr<McapWriter> writer_;
  // The output stage's.
  LiveFrameEncoder encoder_;
  PathStore path_;
  std::size_t path_version_written_ = 0;
  TimeNs next_path_t_ns_ = 0;
  std::vector<char> path_text_;  // kPathTextBytes
  std::uint64_t images_ = 0;
  // The VO thread's.
  bool frame_offered_ = false;
  TimeNs next_frame_t_ns_ = 0;
  pipeline::SlotMailbox<LiveFrame, kMcapFrameSlots> frames_;
  std::atomic<std::uint64_t> deferred_{0};
};

// True for a path that names an MCAP file (".mcap").
bool is_mcap_path(const std::string& path);

}  // namespace uno::io
