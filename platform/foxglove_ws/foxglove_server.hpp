// FoxgloveServer: `uno run --foxglove [HOST:]PORT`, the live view. A
// PoseSink whose write() (on the pipeline's output stage, or the VO thread
// inline) copies the estimate into a preallocated slot of a lock-free
// mailbox (pipeline/slot_mailbox.hpp) to the sender thread; it never
// waits, locks, allocates or makes a syscall. The sender takes the queued
// estimates every 20 ms (sooner when a socket wakes it). With every slot
// queued (the sender starved of CPU) the oldest is dropped and counted.
//
// offer_frame() (the VO thread, after each frame) does the same for the
// image channels, at most every kLiveImagePeriod and only while a client
// subscribes to them: it copies the frame's pixels, tracked features and
// stage profile into one of kLiveFrameSlots preallocated slots
// (io/live_frame.hpp); the sender encodes (io/live_frame_encoder.hpp, as
// the MCAP file does) and sends.
//
// The sender thread owns everything else: the listening socket, up to
// kMaxLiveClients connections (live_client.hpp: each a bounded ring that
// drops its oldest frame for a slow client), the path so far
// (io/path_store.hpp, sent at most once per kPathPeriod), the latest image
// messages (latest_message.hpp). It serves the Foxglove WebSocket protocol
// (foxglove.websocket.v1): serverInfo, an advertise of the channels of
// foxglove_protocol.hpp (JSON, JSON Schema), subscribe and unsubscribe,
// and Message Data for each subscription.
#pragma once

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "foxglove_ws/latest_message.hpp"
#include "foxglove_ws/listen_spec.hpp"
#include "foxglove_ws/live_client.hpp"
#include "io/live_frame.hpp"
#include "io/live_frame_encoder.hpp"
#include "io/path_store.hpp"
#include "pipeline/slot_mailbox.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame.hpp"
#include "uno/odometry.hpp"
#include "uno/pose_sink.hpp"

namespace uno::platform {

inline constexpr std::size_t kFoxgloveQueueSlots = 64;
inline constexpr std::size_t kMaxLiveClients = 4;
// flush() waits at most this long for the clients to take what is queued.
inline constexpr std::chrono::milliseconds kLiveFlushTimeout{2000};

struct FoxgloveCounters {
  std::uint64_t estimates = 0;        // taken by write()
  std::uint64_t queue_dropped = 0;    // estimates lost because every slot was queued (the oldest is dropped)
  std::uint64_t clients = 0;          // connections accepted
  std::uint64_t clients_refused = 0;  // over kMaxLiveClients
  std::uint64_t frames_sent = 0;      // to every client, closed ones included
  std::uint64_t frames_dropped = 0;   // oldest frames dropped for slow clients
  std::uint64_t images = 0;           // frame copies the sender encoded
  std::uint64_t images_dropped = 0;   // frame copies replaced before the sender took them
  double sender_cpu_ms = 0;           // the sender thread's CPU time so far
};

class FoxgloveServer final : public PoseSink {
 public:
  // camera: the frames' (it sizes the frame slots and gives /uno/camera_info).
  static Result<std::unique_ptr<FoxgloveServer>> open(const ListenSpec& spec, const CameraIntrinsics& camera);
  ~FoxgloveServer() override;
  FoxgloveServer(const FoxgloveServer&) = delete;
  FoxgloveServer& operator=(const FoxgloveServer&) = delete;

  Status write(const PoseEstimate& estimate) override;
  // Sends the final path and waits (bounded by kLiveFlushTimeout) until
  // every client has taken what is queued for it.
  Status flush() override;
  // The VO thread, after odometry.process(frame): a copy for the image
  // channels when one is due and subscribed; else returns at once. Never
  // waits, locks, allocates or makes a syscall.
  void offer_frame(const Frame& frame, const Odometry& odometry);

  // The port listened on (the kernel's choice for port 0).
  int port() const { return port_; }
  // Blocks until some client subscribes to /uno/pose or the timeout passes; true if one did.
  bool wait_for_subscriber(std::chrono::milliseconds timeout) const;
  FoxgloveCounters counters() const;
  // "ws://HOST:PORT: N clients, ..." with the counters.
  std::string summary() const;

 private:
  FoxgloveServer(int listen_fd, int wake_fd, const ListenSpec& spec, int port, const CameraIntrinsics& camera);
  void run();
  void drain_estimates();
  void drain_frames();
  void publish_frame(const io::LiveFrame& frame);
  void accept_clients();
  void serve_flush(std::chrono::steady_clock::time_point now);
  void update_counters();

  int listen_fd_, wake_fd_;
  ListenSpec spec_;
  int port_;
  // Sender thread only.
  io::PathStore path_;
  std::vector<std::unique_ptr<LiveClient>> clients_;
  std::size_t path_version_sent_ = 0;
  std::chrono::steady_clock::time_point next_path_{};
  std::uint64_t flush_served_ = 0;
  io::LiveFrameEncoder encoder_;
  LatestMessages latest_;  // the encoder's
  // VO thread only.
  std::chrono::steady_clock::time_point next_frame_due_{};
  pipeline::SlotMailbox<PoseEstimate, kFoxgloveQueueSlots> estimates_queue_;  // write() -> sender
  pipeline::SlotMailbox<io::LiveFrame, io::kLiveFrameSlots> frames_queue_;    // offer_frame() -> sender
  std::atomic<bool> stop_{false};
  std::atomic<std::uint64_t> flush_requested_{0}, flush_done_{0};
  std::atomic<int> pose_subscribers_{0};
  std::atomic<int> frame_subscribers_{0};  // clients subscribed to an image channel or the stage times
  std::atomic<std::uint64_t> estimates_{0}, clients_accepted_{0}, clients_refused_{0};
  std::atomic<std::uint64_t> frames_sent_{0}, frames_dropped_{0}, images_{0};
  std::atomic<std::int64_t> sender_cpu_ns_{0};
  std::thread thread_;
};

}  // namespace uno::platform
