#include "foxglove_ws/foxglove_server.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>

#include <netdb.h>
#include <netinet/in.h>

namespace uno::platform {
namespace {

constexpr int kListenBacklog = 8;
// The sender takes the queued estimates on this beat: no wake-up (a
// syscall, and on a busy board a switch to the sender) per frame on the
// VO's path, for at most this much more latency in the viewer.
constexpr int kSenderPeriodMs = 20;
constexpr std::size_t kTextBytes = 512;  // a pose or state text (~200 characters)

std::int64_t thread_cpu_ns() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// A non-blocking listening TCP socket, or the error naming the address.
Result<int> listen_on(const ListenSpec& spec, int* port) {
  addrinfo hints{};
  hints.ai_family = spec.host.empty() ? AF_INET : AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(spec.port);
  if (const int rc = ::getaddrinfo(spec.host.empty() ? nullptr : spec.host.c_str(), service.c_str(), &hints, &found);
      rc != 0) {
    return usage_error("--foxglove " + spec.describe() + ": " + ::gai_strerror(rc));
  }
  int fd = -1, error = 0;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd < 0) {
      error = errno;
      continue;
    }
    const int one = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, kListenBacklog) != 0) {
      error = errno;
      ::close(fd);
      fd = -1;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) return runtime_error("--foxglove " + spec.describe() + ": cannot listen: " + std::strerror(error));
  sockaddr_storage bound{};
  socklen_t length = sizeof bound;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&bound), &length);
  *port = ntohs(bound.ss_family == AF_INET6 ? reinterpret_cast<sockaddr_in6*>(&bound)->sin6_port
                                            : reinterpret_cast<sockaddr_in*>(&bound)->sin_port);
  return fd;
}

}  // namespace

Result<std::unique_ptr<FoxgloveServer>> FoxgloveServer::open(const ListenSpec& spec, const CameraIntrinsics& camera) {
  int port = 0;
  auto fd = listen_on(spec, &port);
  if (!fd) return fd.error();
  const int wake = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake < 0) {
    ::close(*fd);
    return runtime_error(std::string("--foxglove: eventfd: ") + std::strerror(errno));
  }
  return std::unique_ptr<FoxgloveServer>(new FoxgloveServer(*fd, wake, spec, port, camera));
}

FoxgloveServer::FoxgloveServer(int listen_fd, int wake_fd, const ListenSpec& spec, int port,
                               const CameraIntrinsics& camera)
    : listen_fd_(listen_fd),
      wake_fd_(wake_fd),
      spec_(spec),
      port_(port),
      encoder_(camera),
      latest_{&encoder_.image(), &encoder_.features(), &encoder_.calibration()} {
  spec_.port = port;
  for (std::size_t i = 0; i < kMaxLiveClients; ++i) clients_.push_back(std::make_unique<LiveClient>(path_, latest_));
  frames_queue_.for_each_slot([&camera](io::LiveFrame& slot) { slot.configure(camera.width, camera.height); });
  thread_ = std::thread([this] { run(); });
}

FoxgloveServer::~FoxgloveServer() {
  stop_.store(true, std::memory_order_release);
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
  thread_.join();
  for (auto& client : clients_) client->close();
  ::close(listen_fd_);
  ::close(wake_fd_);
}

Status FoxgloveServer::write(const PoseEstimate& estimate) {
  estimates_.fetch_add(1, std::memory_order_relaxed);
  estimates_queue_.push(estimate);  // a refusal is counted by the mailbox
  return ok_status();
}

void FoxgloveServer::offer_frame(const Frame& frame, const Odometry& odometry) {
  if (frame_subscribers_.load(std::memory_order_relaxed) == 0) return;
  const auto now = std::chrono::steady_clock::now();
  if (now < next_frame_due_) return;
  io::LiveFrame* slot = frames_queue_.claim();
  if (slot == nullptr) return;
  next_frame_due_ = now + io::kLiveImagePeriod;
  // A frame of another size than the camera's (not expected) leaves the slot as it was: the previous image again.
  slot->capture(frame, odometry);
  frames_queue_.publish();
}

Status FoxgloveServer::flush() {
  const std::uint64_t request = flush_requested_.fetch_add(1, std::memory_order_acq_rel) + 1;
  const std::uint64_t one = 1;
  [[maybe_unused]] const ssize_t n = ::write(wake_fd_, &one, sizeof one);
  const auto deadline = std::chrono::steady_clock::now() + kLiveFlushTimeout;
  while (flush_done_.load(std::memory_order_acquire) < request && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return ok_status();
}

bool FoxgloveServer::wait_for_subscriber(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (pose_subscribers_.load(std::memory_order_acquire) == 0) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

void FoxgloveServer::run() {
  std::array<pollfd, 2 + kMaxLiveClients> fds{};
  while (!stop_.load(std::memory_order_acquire)) {
    fds[0] = {wake_fd_, POLLIN, 0};
    fds[1] = {listen_fd_, POLLIN, 0};
    for (std::size_t i = 0; i < kMaxLiveClients; ++i) {
      const LiveClient& c = *clients_[i];
      fds[2 + i] = {-1, 0, 0};
      if (c.connected()) fds[2 + i] = {c.fd(), static_cast<short>(POLLIN | (c.wants_write() ? POLLOUT : 0)), 0};
    }
    ::poll(fds.data(), fds.size(), kSenderPeriodMs);
    if (fds[0].revents & POLLIN) {
      std::uint64_t wakes = 0;
      [[maybe_unused]] const ssize_t n = ::read(wake_fd_, &wakes, sizeof wakes);
    }
    drain_estimates();
    drain_frames();
    if (fds[1].revents & POLLIN) accept_clients();
    const auto now = std::chrono::steady_clock::now();
    if (now >= next_path_ && path_.version() != path_version_sent_) {
      for (auto& c : clients_) c->request_path();
      path_version_sent_ = path_.version();
      next_path_ = now + io::kPathPeriod;
    }
    for (std::size_t i = 0; i < kMaxLiveClients; ++i) {
      LiveClient& c = *clients_[i];
      if (c.connected() && (fds[2 + i].revents & (POLLIN | POLLHUP | POLLERR))) c.on_readable();
      if (c.wants_write()) c.on_writable();
    }
    serve_flush(now);
    update_counters();
    sender_cpu_ns_.store(thread_cpu_ns(), std::memory_order_relaxed);
  }
}

void FoxgloveServer::drain_estimates() {
  char text[kTextBytes];
  PoseEstimate e;
  while (estimates_queue_.pop(&e)) {
    const auto t_ns = static_cast<std::uint64_t>(e.t_ns < 0 ? 0 : e.t_ns);
    if (const std::size_t n = io::format_tracking_state(e, text, sizeof text); n > 0) {
      for (auto& c : clients_) c->publish(LiveChannel::kState, t_ns, {text, n});
    }
    if (!e.has_pose()) continue;
    path_.push({e.t_ns, e.T_world_cam});
    if (const std::size_t n = io::format_pose_in_frame(e, text, sizeof text); n > 0) {
      for (auto& c : clients_) c->publish(LiveChannel::kPose, t_ns, {text, n});
    }
  }
}

void FoxgloveServer::drain_frames() {
  while (const io::LiveFrame* frame = frames_queue_.take()) {
    if (frame->frames > 0) publish_frame(*frame);
    frames_queue_.release();
  }
}

// Formats the image channels once; each client sends them when it can.
void FoxgloveServer::publish_frame(const io::LiveFrame& frame) {
  encoder_.encode(frame);
  const io::EncodedMessage& stages = encoder_.stages();
  for (auto& c : clients_) {
    c->request_latest(LiveChannel::kImage);
    c->request_latest(LiveChannel::kFeatures);
    c->request_latest(LiveChannel::kCalibration);
    if (stages.bytes > 0) c->publish(LiveChannel::kStages, stages.t_ns, stages.view());
  }
  images_.fetch_add(1, std::memory_order_relaxed);
}

void FoxgloveServer::accept_clients() {
  for (;;) {
    const int fd = ::accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    LiveClient* free_client = nullptr;
    for (std::size_t i = 0; i < kMaxLiveClients && free_client == nullptr; ++i) {
      if (!clients_[i]->connected()) free_client = clients_[i].get();
    }
    if (free_client == nullptr) {
      ::close(fd);
      clients_refused_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    free_client->attach(fd);
    clients_accepted_.fetch_add(1, std::memory_order_relaxed);
  }
}

// A flush is served once every estimate before it is queued, the final
// path is asked for, and every client has taken everything.
void FoxgloveServer::serve_flush(std::chrono::steady_clock::time_point now) {
  const std::uint64_t requested = flush_requested_.load(std::memory_order_acquire);
  if (requested == flush_served_) return;
  if (path_.version() != path_version_sent_) {
    for (auto& c : clients_) c->request_path();
    path_version_sent_ = path_.version();
    next_path_ = now + io::kPathPeriod;
  }
  for (const auto& c : clients_) {
    if (!c->idle()) return;
  }
  flush_served_ = requested;
  flush_done_.store(requested, std::memory_order_release);
}

void FoxgloveServer::update_counters() {
  std::uint64_t sent = 0, dropped = 0;
  int subscribers = 0, frame_subscribers = 0;
  for (std::size_t i = 0; i < kMaxLiveClients; ++i) {
    const LiveClient& client = *clients_[i];
    sent += client.counters().frames_sent;
    dropped += client.counters().frames_dropped;
    if (!client.connected()) continue;
    if (client.subscribed(LiveChannel::kPose)) ++subscribers;
    if (client.subscribed(LiveChannel::kImage) || client.subscribed(LiveChannel::kFeatures) ||
        client.subscribed(LiveChannel::kStages)) {
      ++frame_subscribers;
    }
  }
  frames_sent_.store(sent, std::memory_order_relaxed);
  frames_dropped_.store(dropped, std::memory_order_relaxed);
  pose_subscribers_.store(subscribers, std::memory_order_release);
  frame_subscribers_.store(frame_subscribers, std::memory_order_relaxed);
}

FoxgloveCounters FoxgloveServer::counters() const {
  FoxgloveCounters c;
  c.estimates = estimates_.load(std::memory_order_relaxed);
  c.queue_dropped = estimates_queue_.dropped();
  c.clients = clients_accepted_.load(std::memory_order_relaxed);
  c.clients_refused = clients_refused_.load(std::memory_order_relaxed);
  c.frames_sent = frames_sent_.load(std::memory_order_relaxed);
  c.frames_dropped = frames_dropped_.load(std::memory_order_relaxed);
  c.images = images_.load(std::memory_order_relaxed);
  c.images_dropped = frames_queue_.dropped();
  c.sender_cpu_ms = static_cast<double>(sender_cpu_ns_.load(std::memory_order_relaxed)) * 1e-6;
  return c;
}

// One formatted line, then one string (see MavlinkSink::summary: the
// allocation test compares runs, and a string grown piece by piece would
// allocate a varying number of times).
std::string FoxgloveServer::summary() const {
  const FoxgloveCounters c = counters();
  char line[320];
  std::snprintf(line, sizeof line,
                "%s: %llu client%s (%llu refused), %llu frames sent (%llu images); dropped %llu estimates, %llu "
                "images (queue full), %llu frames (slow clients); sender thread CPU %.1f ms",
                spec_.describe().c_str(), static_cast<unsigned long long>(c.clients), c.clients == 1 ? "" : "s",
                static_cast<unsigned long long>(c.clients_refused), static_cast<unsigned long long>(c.frames_sent),
                static_cast<unsigned long long>(c.images), static_cast<unsigned long long>(c.queue_dropped),
                static_cast<unsigned long long>(c.images_dropped), static_cast<unsigned long long>(c.frames_dropped),
                c.sender_cpu_ms);
  return line;
}

}  // namespace uno::platform
