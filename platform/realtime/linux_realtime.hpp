// Real-time scheduling of the pipeline's stage threads on Linux, for live
// runs on the onboard computer (`uno run --realtime`):
//   - SCHED_FIFO at a fixed priority per stage (capture above VO above the
//     back-end above output: a frame the camera delivered must be taken
//     before it is overwritten; output can wait);
//   - CPU affinity: VO alone on the last CPU, the back-end on the one
//     before it (on CPU 0 with 2 CPUs), capture and output on CPU 0 (VO is
//     the long-running stage; keeping its caches warm matters most);
//   - mlockall(MCL_CURRENT) once the stages are set up, so that no page of
//     the preallocated buffers is paged out.
// Each step fails soft: without the privilege (CAP_SYS_NICE, CAP_IPC_LOCK or
// the rlimits) it prints one warning naming the step and the run goes on at
// normal priority.
#pragma once

#include <atomic>
#include <cstdio>

#include "pipeline/stage_thread_hook.hpp"

namespace uno::platform {

class LinuxRealtime final : public pipeline::StageThreadHook {
 public:
  explicit LinuxRealtime(std::FILE* warnings) : warnings_(warnings) {}
  void on_stage_start(pipeline::Stage stage) override;

  // Steps that failed (warned), for the caller's summary and tests.
  int failures() const { return failures_.load(std::memory_order_relaxed); }

 private:
  void set_priority(pipeline::Stage stage);
  void set_affinity(pipeline::Stage stage);
  void lock_memory();
  void warn(pipeline::Stage stage, const char* step, int error);

  std::FILE* warnings_;
  std::atomic<int> failures_{0};  // stage threads call in concurrently
};

}  // namespace uno::platform
