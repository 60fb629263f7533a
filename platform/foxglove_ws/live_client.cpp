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

LiveClient::LiveClient(const PathStore& path)
    : path_(path), in_(kClientRequestBytes), out_(kLargeFrameBytes), queue_(kClientQueueFrames) {}

void LiveClient::attach(int fd) {
  fd_ = fd;
  open_ = false;
  in_bytes_ = out_bytes_ = out_sent_ = 0;
  head_ = queued_ = 0;
  path_pending_ = false;
  subscription_count_ = 0;
}

void LiveClient::close() {
  if (fd_ < 0) return;
  ::close(fd_);
  fd_ = -1;
  open_ = false;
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
      subscriptions_[subscription_count_++] = {s.id, static_cast<LiveChannel>(s.channel_id)};
      if (s.channel_id == static_cast<std::uint32_t>(LiveChannel::kPath)) path_pending_ = true;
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

// The next frame into out_: the oldest queued one, else the latest path.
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
  if (!path_pending_) return false;
  path_pending_ = false;
  const auto poses = path_.poses();
  if (poses.empty()) return false;
  constexpr std::size_t kOffset = kMaxWsHeaderBytes + kMessageDataHeaderBytes;
  char* text = reinterpret_cast<char*>(out_.data()) + kOffset;
  const std::size_t json = io::format_poses_in_frame(poses, text, kLargeFrameBytes - kOffset);
  if (json == 0) return false;
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < subscription_count_; ++i) {
    if (subscriptions_[i].channel == LiveChannel::kPath) id = subscriptions_[i].id;
  }
  // The header goes right before the text: its length depends on the text's.
  const std::size_t payload = kMessageDataHeaderBytes + json;
  std::uint8_t header[kMaxWsHeaderBytes];
  const std::size_t header_bytes = write_ws_header(WsOpcode::kBinary, payload, header);
  std::uint8_t* start = out_.data() + kOffset - kMessageDataHeaderBytes - header_bytes;
  std::memcpy(start, header, header_bytes);
  write_message_data_header(id, static_cast<std::uint64_t>(poses.back().t_ns < 0 ? 0 : poses.back().t_ns),
                            start + header_bytes);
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
