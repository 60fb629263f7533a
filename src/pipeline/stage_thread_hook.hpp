// StageThreadHook: lets a platform adapter configure each stage's thread
// (real-time priority, CPU affinity, locked memory) without the pipeline
// knowing any operating system: src/ stays portable, the Linux calls live
// in platform/ (platform/realtime).
#pragma once

namespace uno::pipeline {

enum class Stage { kCapture, kVo, kOutput };

inline const char* to_string(Stage stage) {
  switch (stage) {
    case Stage::kCapture: return "capture";
    case Stage::kVo: return "vo";
    case Stage::kOutput: return "output";
  }
  return "?";
}

class StageThreadHook {
 public:
  virtual ~StageThreadHook() = default;
  // Called on the thread that runs `stage`, before its first frame. Inline
  // (--threads 1) it is called once, for kCapture, on the calling thread
  // that runs every stage; at 2 threads the VO thread also runs output. At
  // 2 and 3 threads the capture call comes after the workers have started.
  // Must not fail the run: an adapter that cannot apply a setting warns.
  virtual void on_stage_start(Stage stage) = 0;
};

}  // namespace uno::pipeline
