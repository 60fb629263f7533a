// An eventfd that libcamera's thread writes to when a request completes (or
// the camera goes away), so that the capture thread can poll() it next to the
// stop signals' fd with a timeout, as the V4L2 adapter polls its device.
#pragma once

#include <memory>

#include "uno/result.hpp"

namespace uno::platform {

class WakeFd {
 public:
  static Result<std::unique_ptr<WakeFd>> create();
  ~WakeFd();
  WakeFd(const WakeFd&) = delete;
  WakeFd& operator=(const WakeFd&) = delete;

  int fd() const { return fd_; }
  void wake() const;   // async-signal-safe, never blocks
  void drain() const;  // resets the counter after poll() said readable

 private:
  explicit WakeFd(int fd) : fd_(fd) {}
  int fd_;
};

}  // namespace uno::platform
