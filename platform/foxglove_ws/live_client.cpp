#include "foxglove_ws/live_client.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string_view>

#include "foxglove_ws/http_upgrade.hpp"
#include "foxglove_ws/websocket_frame.hpp"

namespace uno::platform {

LiveClient::LiveClient(const io::PathStore& path, const LatestMessages& latest)
    : path_(path), latest_(latest), in_(kClientRequestBytes), out_(kLargeFrameBytes), queue_(kClientQueueFrames) {}

void LiveClient::attach(int fd) {
  fd_ = fd;
  open_ = false;
  in_bytes_ = out_bytes_ = out_sent_ = 0;
  head_ = queued_ = 0;
  path_pending_ = false;
  latest_pending_.fill(false);
  subscription_count_ = 0;
}

void LiveClient::close() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  open_ = false;
}

void LiveClient::request_latest(LiveChannel channel) {
  const LatestMessage* message = latest_.of(channel);
  if (!connected() || message == nullptr || message->bytes == 0 || !subscribed(channel)) return;
  bool& pending = latest_pending_[static_cast<std::size_t>(channel)];
  if (pending) ++counters_.frames_dropped;  // the previous one was never sent: replaced
  pending = true;
}

std::size_t LiveClient::latest_pending_count() const {
  std::size_t n = 0;
  for (const bool pending : latest_pending_) n += pending ? 1 : 0;
  return n;
}

std::uint32_t LiveClient::subscription_id(LiveChannel channel) const {
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < subscription_count_; ++i) {
    if (subscriptions_[i].channel == channel) id = subscriptions_[i].id;
  }
  return id;
}

bool LiveClient::subscribed(LiveChannel channel) const {
  for (std::size_t i = 0; i < subscription_count_; ++i) {
    if (subscriptions_[i].channel == channel) return true;
  }
  return false;
}

void LiveClient::on_readable() {
  while (connected()) {
    if (in_bytes_ == in_.size()) return close();  // a request larger than any this protocol has
    const ssize_t n = ::recv(fd_, in_.data() + in_bytes_, in_.size() - in_bytes_, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) return close();
    if (n < 0) return;
    in_bytes_ += static_cast<std::size_t>(n);
    if (open_) {
      handle_frames();
    } else {
      handle_handshake();
    }
  }
}

// The response, then (on success) serverInfo and advertise, in one buffer.
void LiveClient::handle_handshake() {
  const UpgradeRequest request = parse_upgrade_request(
      std::string_view(reinterpret_cast<const char*>(in_.data()), in_bytes_));
  if (request.status == UpgradeRequest::Status::kIncomplete) return;
  out_sent_ = 0;
  out_bytes_ = format_upgrade_response(request, reinterpret_cast<char*>(out_.data()), out_.size());
  if (request.status == UpgradeRequest::Status::kReject) {
    on_writable();
    return close();
  }
  char* text = reinterpret_cast<char*>(out_.data()) + kLargeFrameBytes / 2;  // room for the texts, then framed
  const std::size_t info = format_server_info(text, kLargeFrameBytes / 4);
  const bool framed = info > 0 && append_text_frame({text, info});
  const std::size_t advertise = format_advertise(text, kLargeFrameBytes / 4);
  if (!framed || advertise == 0 || !append_text_frame({text, advertise})) return close();
  std::memmove(in_.data(), in_.data() + request.request_bytes, in_bytes_ - request.request_bytes);
  in_bytes_ -= request.request_bytes;
  open_ = true;
  handle_frames();
}

// Frames the text after what out_ holds (the texts are formatted into the
// buffer's upper half, which the frames never reach).
bool LiveClient::append_text_frame(std::span<const char> text) {
  if (out_bytes_ + kMaxWsHeaderBytes + text.size() > kLargeFrameBytes / 2) return false;
  out_bytes_ += write_ws_header(WsOpcode::kText, text.size(), out_.data() + out_bytes_);
  std::memmove(out_.data() + out_bytes_, text.data(), text.size());
  out_bytes_ += text.size();
  return true;
}

void LiveClient::handle_frames() {
  std::size_t used = 0;
  while (connected()) {
    const ClientFrame frame = parse_client_frame(std::span(in_.data() + used, in_bytes_ - used),
                                                 kClientRequestBytes - kMaxWsHeaderBytes - 4);
    if (frame.status == ClientFrame::Status::kIncomplete) break;
    if (frame.status == ClientFrame::Status::kProtocolError) return close();
    const std::span<const std::uint8_t> payload(in_.data() + used + frame.payload_offset, frame.payload_bytes);
    used += frame.frame_bytes;
    if (frame.opcode == WsOpcode::kText) {
      handle_request(std::string_view(reinterpret_cast<const char*>(payload.data()), payload.size()));
    } else if (frame.opcode == WsOpcode::kPing) {
      send_control(WsOpcode::kPong, payload);
    } else if (frame.opcode == WsOpcode::kClose) {
      send_control(WsOpcode::kClose, payload.subspan(0, std::min<std::size_t>(payload.size(), 2)));
      on_writable();
      return close();
    }
  }
  if (!connected()) return;
  std::memmove(in_.data(), in_.data() + used, in_bytes_ - used);
  in_bytes_ -= used;
}

void LiveClient::handle_request(std::string_view json) {
  const ClientRequest request = parse_client_request(json);
  for (std::size_t r = 0; r < request.count; ++r) {
    const ClientRequest::Subscription& s = request.subscriptions[r];
    if (request.op == ClientRequest::Op::kSubscribe && subscription_count_ < kMaxClientSubscriptions &&
        s.channel_id >= 1 && s.channel_id <= kLiveChannelCount) {
      const auto channel = static_cast<LiveChannel>(s.channel_id);
      subscriptions_[subscription_count_++] = {s.id, channel};
      if (channel == LiveChannel::kPath) path_pending_ = true;
      request_latest(channel);  // the calibration, and the last image, right away
    } else if (request.op == ClientRequest::Op::kUnsubscribe) {
      for (std::size_t i = 0; i < subscription_count_; ++i) {
        if (subscriptions_[i].id != s.id) continue;
        subscriptions_[i] = subscriptions_[--subscription_count_];
        break;
      }
    }
  }
}

void LiveClient::publish(LiveChannel channel, std::uint64_t t_ns, std::span<const char> json) {
  if (!open_) return;
  for (std::size_t i = 0; i < subscription_count_; ++i) {
    if (subscriptions_[i].channel != channel) continue;
    const std::size_t payload = kMessageDataHeaderBytes + json.size();
    if (payload + kMaxWsHeaderBytes > kSmallFrameBytes) return;
    if (queued_ == kClientQueueFrames) {  // drop the oldest: the view wants the present
      head_ = (head_ + 1) % kClientQueueFrames;
      --queued_;
      ++counters_.frames_dropped;
    }
    QueuedFrame& frame = queue_[(head_ + queued_++) % kClientQueueFrames];
    const std::size_t header = write_ws_header(WsOpcode::kBinary, payload, frame.data.data());
    write_message_data_header(subscriptions_[i].id, t_ns, frame.data.data() + header);
    std::memcpy(frame.data.data() + header + kMessageDataHeaderBytes, json.data(), json.size());
    frame.bytes = header + payload;
  }
}

// Control frames jump the queue only when nothing is in flight; otherwise
// they wait as an ordinary frame (at most 125 bytes of payload).
void LiveClient::send_control(WsOpcode opcode, std::span<const std::uint8_t> payload) {
  if (queued_ == kClientQueueFrames) return;
  QueuedFrame& frame = queue_[(head_ + queued_++) % kClientQueueFrames];
  const std::size_t bytes = std::min<std::size_t>(payload.size(), 125);
  const std::size_t header = write_ws_header(opcode, bytes, frame.data.data());
  std::memcpy(frame.data.data() + header, payload.data(), bytes);
  frame.bytes = header + bytes;
}

// The next frame into out_: the oldest queued one, else a latest message,
// else the path.
bool LiveClient::load_next_frame() {
  out_bytes_ = out_sent_ = 0;
  if (queued_ > 0) {
    const QueuedFrame& frame = queue_[head_];
    std::memcpy(out_.data(), frame.data.data(), frame.bytes);
    out_bytes_ = frame.bytes;
    head_ = (head_ + 1) % kClientQueueFrames;
    --queued_;
    return true;
  }
  return load_latest() || load_path();
}

// Large texts are put at this offset of out_, then framed in front.
constexpr std::size_t kLargeTextOffset = kMaxWsHeaderBytes + kMessageDataHeaderBytes;

bool LiveClient::load_latest() {
  for (std::size_t c = 0; c < latest_pending_.size(); ++c) {
    if (!latest_pending_[c]) continue;
    latest_pending_[c] = false;
    const auto channel = static_cast<LiveChannel>(c);
    const LatestMessage& message = *latest_.of(channel);
    if (message.bytes == 0 || message.bytes > kLargeFrameBytes - kLargeTextOffset) continue;
    std::memcpy(out_.data() + kLargeTextOffset, message.text.data(), message.bytes);
    return frame_large_text(channel, message.t_ns, message.bytes);
  }
  return false;
}

bool LiveClient::load_path() {
  if (!path_pending_) return false;
  path_pending_ = false;
  const auto poses = path_.poses();
  if (poses.empty()) return false;
  char* text = reinterpret_cast<char*>(out_.data()) + kLargeTextOffset;
  const std::size_t json = io::format_poses_in_frame(poses, text, kLargeFrameBytes - kLargeTextOffset);
  if (json == 0) return false;
  return frame_large_text(LiveChannel::kPath, static_cast<std::uint64_t>(poses.back().t_ns < 0 ? 0 : poses.back().t_ns),
                          json);
}

// The text is at kLargeTextOffset; its headers go right before it (their
// length depends on the text's).
bool LiveClient::frame_large_text(LiveChannel channel, std::uint64_t t_ns, std::size_t text_bytes) {
  const std::size_t payload = kMessageDataHeaderBytes + text_bytes;
  std::uint8_t header[kMaxWsHeaderBytes];
  const std::size_t header_bytes = write_ws_header(WsOpcode::kBinary, payload, header);
  std::uint8_t* start = out_.data() + kLargeTextOffset - kMessageDataHeaderBytes - header_bytes;
  std::memcpy(start, header, header_bytes);
  write_message_data_header(subscription_id(channel), t_ns, start + header_bytes);
  out_sent_ = static_cast<std::size_t>(start - out_.data());
  out_bytes_ = out_sent_ + header_bytes + payload;
  return true;
}

void LiveClient::on_writable() {
  while (connected()) {
    if (out_sent_ == out_bytes_ && !load_next_frame()) return;
    const ssize_t n = ::send(fd_, out_.data() + out_sent_, out_bytes_ - out_sent_, MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) return;
    if (n <= 0) return close();
    out_sent_ += static_cast<std::size_t>(n);
    if (out_sent_ == out_bytes_ && open_) ++counters_.frames_sent;
  }
}

}  // namespace uno::platform
