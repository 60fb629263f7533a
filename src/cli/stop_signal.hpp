// Ctrl-C (SIGINT) and SIGTERM as a request to stop a run cleanly: the
// handler only raises an atomic flag; the pipeline's capture stage checks it
// before each frame, so the frame in flight finishes, the output is flushed
// and renamed, and the summary is printed as at the end of the stream.
#pragma once

#include <atomic>
#include <csignal>

namespace uno::cli {

// Exit code of a run stopped by a signal: 128 + SIGINT, as a shell reports
// a process Ctrl-C killed.
inline constexpr int kInterruptedExitCode = 128 + SIGINT;

// Installs the handlers for its lifetime (one at a time; the previous
// handlers come back when it goes).
class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  // The flag the handler raises (for PipelineOptions::stop_requested).
  const std::atomic<bool>* flag() const;
  bool raised() const { return flag()->load(std::memory_order_acquire); }

 private:
  struct sigaction previous_int_ {};
  struct sigaction previous_term_ {};
};

}  // namespace uno::cli
