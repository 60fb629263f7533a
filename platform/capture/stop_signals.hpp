// Ctrl-C (SIGINT) and SIGTERM as the clean end of a camera stream: a live
// source has no end of its own, and a signal that killed the process would
// lose the summary and the trajectory file's last buffered poses.
//
// install() blocks both signals in the calling thread, which must be the
// main thread before any other starts (threads inherit the mask, so no
// thread takes them), and reads them from a signalfd that the capture
// source polls next to the camera. The destructor drops the signals that
// came after the first (they would kill the process as the mask is
// restored, its buffered output unwritten) and restores the mask.
// No handler and no global flag: the signal arrives as data on an fd.
#pragma once

#include <memory>

#include "uno/result.hpp"

namespace uno::platform {

class StopSignals {
 public:
  static Result<std::unique_ptr<StopSignals>> install();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  int fd() const { return fd_; }  // readable once a signal came
  // Consumes a pending signal; true if there was one.
  bool take() const;

  struct Mask;  // the saved sigset_t (stop_signals.cpp)

 private:
  StopSignals(int fd, std::unique_ptr<Mask> previous);
  int fd_;
  std::unique_ptr<Mask> previous_;
};

}  // namespace uno::platform
