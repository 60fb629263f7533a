#include "realtime/linux_realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace uno::platform {
namespace {

// Below the kernel's own threaded IRQ handlers (50) would starve the camera
// driver: stay above ordinary threads (0) and below 50.
constexpr int kCapturePriority = 45;
constexpr int kVoPriority = 40;
// The window solve is collected by the front-end one frame later: it must
// finish within a frame, but the front-end's own frame comes first.
constexpr int kBackendPriority = 38;
constexpr int kOutputPriority = 35;

int priority_of(pipeline::Stage stage) {
  switch (stage) {
    case pipeline::Stage::kCapture: return kCapturePriority;
    case pipeline::Stage::kVo: return kVoPriority;
    case pipeline::Stage::kBackend: return kBackendPriority;
    case pipeline::Stage::kOutput: return kOutputPriority;
  }
  return kOutputPriority;
}

// VO alone on the last CPU; the back-end on the one before it when there
// are three or more, else with capture and output on CPU 0 (capture
// outranks it there).
int cpu_of(pipeline::Stage stage, int cpus) {
  if (stage == pipeline::Stage::kVo) return cpus - 1;
  if (stage == pipeline::Stage::kBackend && cpus >= 3) return cpus - 2;
  return 0;
}

}  // namespace

void LinuxRealtime::on_stage_start(pipeline::Stage stage) {
  set_priority(stage);
  set_affinity(stage);
  // The capture call comes after the workers started (see StageThreadHook):
  // by then every stage buffer and thread stack exists and gets locked.
  if (stage == pipeline::Stage::kCapture) lock_memory();
}

void LinuxRealtime::set_priority(pipeline::Stage stage) {
  sched_param param{};
  param.sched_priority = priority_of(stage);
  if (const int error = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param); error != 0) {
    warn(stage, "SCHED_FIFO priority", error);
  }
}

void LinuxRealtime::set_affinity(pipeline::Stage stage) {
  const long cpus = sysconf(_SC_NPROCESSORS_ONLN);
  if (cpus < 2) return;  // nothing to separate
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu_of(stage, static_cast<int>(cpus)), &set);
  if (const int error = pthread_setaffinity_np(pthread_self(), sizeof set, &set); error != 0) {
    warn(stage, "CPU affinity", error);
  }
}

void LinuxRealtime::lock_memory() {
  if (mlockall(MCL_CURRENT) != 0) warn(pipeline::Stage::kCapture, "mlockall", errno);
}

void LinuxRealtime::warn(pipeline::Stage stage, const char* step, int error) {
  failures_.fetch_add(1, std::memory_order_relaxed);
  // One fprintf per warning: glibc locks the stream per call, so warnings
  // from concurrently starting stages do not interleave.
  std::fprintf(warnings_, "uno run: warning: --realtime: %s for the %s stage not applied (%s); running without it\n",
               step, pipeline::to_string(stage), std::strerror(error));
}

}  // namespace uno::platform
