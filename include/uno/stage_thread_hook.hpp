// StageThreadHook: lets the application configure each thread uno runs a
// stage on (real-time priority, CPU affinity, locked memory) without uno
// knowing any operating system: the library stays portable, and the Linux
// calls live in the application or in platform/ (platform/realtime, which
// `uno run --realtime` uses).
#pragma once

namespace uno {

// kBackend is the window bundle adjustment's own thread, started by the
// Odometry when config.threads >= 4 (see uno/odometry.hpp); the others are
// the pipeline's stage threads.
enum class Stage { kCapture, kVo, kBackend, kOutput };
inline constexpr int kStageCount = 4;

inline const char* to_string(Stage stage) {
  switch (stage) {
    case Stage::kCapture: return "capture";
    case Stage::kVo: return "vo";
    case Stage::kBackend: return "back-end";
    case Stage::kOutput: return "output";
  }
  return "?";
}

class StageThreadHook {
 public:
  virtual ~StageThreadHook() = default;
  // Called on the thread that runs `stage`, before its first frame. Inline
  // (--threads 1) the pipeline calls it once, for kCapture, on the calling
  // thread that runs every stage; at 2 threads the VO thread also runs
  // output. At 2 to 4 threads the capture call comes after the workers
  // have started. kBackend comes from the Odometry's back-end thread when
  // it starts (at Odometry::create), so before any pipeline stage.
  // Called concurrently from different threads; must not fail the run: an
  // adapter that cannot apply a setting warns.
  virtual void on_stage_start(Stage stage) = 0;
};

}  // namespace uno
