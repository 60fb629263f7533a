// LiveClient: one connection to the live view, owned by the server's
// sender thread (never touched by the VO). It reads the opening handshake
// and the client's requests, keeps the client's subscriptions, and queues
// the messages of subscribed channels in a fixed ring of frames.
//
// A slow client never holds anything up: its socket is non-blocking, and
// when its ring is full the OLDEST queued frame is dropped (and counted),
// so a client that catches up sees the present, not a backlog. The path
// and the image channels are not queued at all: a flag asks for the latest
// one (the path formatted straight into the outgoing buffer, the others
// copied from the server's LatestMessages) when the socket can take it.
// Buffers are sized once at construction: no allocation per message.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "foxglove_ws/foxglove_protocol.hpp"
#include "foxglove_ws/latest_message.hpp"
#include "foxglove_ws/websocket_frame.hpp"
#include "io/path_store.hpp"

namespace uno::platform {

inline constexpr std::size_t kClientQueueFrames = 128;
inline constexpr std::size_t kSmallFrameBytes = 640;  // headers and a pose, state or stage-times text
// The path (kMaxPathPoses poses of ~140 characters), an image (~103 kB of
// base64), or the handshake's response and advertise.
inline constexpr std::size_t kLargeFrameBytes = 192 * 1024;
inline constexpr std::size_t kClientRequestBytes = 8192;
inline constexpr std::size_t kMaxClientSubscriptions = 16;

// Over every connection this client slot has served.
struct LiveClientCounters {
  std::uint64_t frames_sent = 0;
  std::uint64_t frames_dropped = 0;  // the oldest queued frame, when the ring was full
};

class LiveClient {
 public:
  // path, latest: the server's, read when sending (same thread).
  LiveClient(const io::PathStore& path, const LatestMessages& latest);

  bool connected() const { return fd_ >= 0; }
  int fd() const { return fd_; }
  void attach(int fd);
  // Reads what the socket has and answers it; closes on EOF, an error or a protocol violation.
  void on_readable();
  // Sends what the socket takes: the frame in flight, then queued frames, then the path.
  void on_writable();
  bool wants_write() const {
    return connected() && (out_sent_ < out_bytes_ || queued_ > 0 || path_pending_ || latest_pending_count() > 0);
  }
  bool idle() const { return !wants_write(); }

  bool subscribed(LiveChannel channel) const;
  // Queues one JSON message of channel if subscribed.
  void publish(LiveChannel channel, std::uint64_t t_ns, std::span<const char> json);
  void request_path() { path_pending_ = connected() && subscribed(LiveChannel::kPath); }
  // Asks for the server's latest message of channel (a LatestMessages one) if subscribed.
  void request_latest(LiveChannel channel);
  void close();

  const LiveClientCounters& counters() const { return counters_; }

 private:
  struct Subscription {
    std::uint32_t id = 0;
    LiveChannel channel = LiveChannel::kPose;
  };
  struct QueuedFrame {
    std::size_t bytes = 0;
    std::array<std::uint8_t, kSmallFrameBytes> data{};
  };

  void handle_handshake();
  void handle_frames();
  void handle_request(std::string_view json);
  bool start_large(std::size_t bytes);
  bool append_text_frame(std::span<const char> text);
  bool load_next_frame();
  bool load_latest();
  bool load_path();
  bool frame_large_text(LiveChannel channel, std::uint64_t t_ns, std::size_t text_bytes);
  std::uint32_t subscription_id(LiveChannel channel) const;
  std::size_t latest_pending_count() const;
  void send_control(WsOpcode opcode, std::span<const std::uint8_t> payload);

  const io::PathStore& path_;
  const LatestMessages& latest_;
  int fd_ = -1;
  bool open_ = false;             // the handshake is done
  std::vector<std::uint8_t> in_;  // request bytes not yet handled
  std::size_t in_bytes_ = 0;
  std::vector<std::uint8_t> out_;  // the frame(s) in flight
  std::size_t out_bytes_ = 0, out_sent_ = 0;
  std::vector<QueuedFrame> queue_;  // ring of kClientQueueFrames
  std::size_t head_ = 0, queued_ = 0;
  bool path_pending_ = false;
  std::array<bool, kLiveChannelCount + 1> latest_pending_{};  // by channel id
  std::array<Subscription, kMaxClientSubscriptions> subscriptions_{};
  std::size_t subscription_count_ = 0;
  LiveClientCounters counters_;
};

}  // namespace uno::platform
