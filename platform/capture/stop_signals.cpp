#include "capture/stop_signals.hpp"

#include <pthread.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace uno::platform {

struct StopSignals::Mask {
  sigset_t set;
};

namespace {

sigset_t stop_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  return set;
}

}  // namespace

Result<std::unique_ptr<StopSignals>> StopSignals::install() {
  const sigset_t set = stop_set();
  auto previous = std::make_unique<Mask>();
  if (const int error = pthread_sigmask(SIG_BLOCK, &set, &previous->set); error != 0) {
    return runtime_error(std::string("blocking SIGINT/SIGTERM: ") + std::strerror(error));
  }
  const int fd = signalfd(-1, &set, SFD_NONBLOCK | SFD_CLOEXEC);
  if (fd < 0) {
    const int error = errno;
    pthread_sigmask(SIG_SETMASK, &previous->set, nullptr);
    return runtime_error(std::string("signalfd: ") + std::strerror(error));
  }
  return std::unique_ptr<StopSignals>(new StopSignals(fd, std::move(previous)));
}

StopSignals::StopSignals(int fd, std::unique_ptr<Mask> previous) : fd_(fd), previous_(std::move(previous)) {}

StopSignals::~StopSignals() {
  // A signal that came after the first (a second Ctrl-C, or timeout(1)
  // signalling the child and then its group) would kill the process as the
  // mask is restored, before its buffered output is written: drop it.
  while (take()) {
  }
  ::close(fd_);
  pthread_sigmask(SIG_SETMASK, &previous_->set, nullptr);
}

bool StopSignals::take() const {
  signalfd_siginfo info{};
  return ::read(fd_, &info, sizeof info) == static_cast<ssize_t>(sizeof info);
}

}  // namespace uno::platform
