// StageTimes: the per-stage CPU-time histograms behind uno::StageProfile
// (uno/stage_profile.hpp), and the scoped timer the stages are measured with.
#pragma once

#include <array>
#include <cstdint>

#include "pipeline/latency_histogram.hpp"
#include "uno/stage_profile.hpp"

namespace uno {

// CPU time of the calling thread, ns.
std::int64_t thread_cpu_now_ns();

class StageTimes {
 public:
  void record(VoStage stage, std::int64_t ns) { of(stage).record(ns); }
  StageProfile profile() const;

 private:
  pipeline::LatencyHistogram& of(VoStage stage) { return histograms_[static_cast<std::size_t>(stage)]; }
  std::array<pipeline::LatencyHistogram, kVoStageCount> histograms_{};
};

// Records the thread CPU time from construction to destruction; a null
// StageTimes times nothing (parts used outside the odometry).
class ScopedStageTimer {
 public:
  ScopedStageTimer(StageTimes* times, VoStage stage)
      : times_(times), stage_(stage), start_ns_(times != nullptr ? thread_cpu_now_ns() : 0) {}
  ~ScopedStageTimer() {
    if (times_ != nullptr) times_->record(stage_, thread_cpu_now_ns() - start_ns_);
  }
  ScopedStageTimer(const ScopedStageTimer&) = delete;
  ScopedStageTimer& operator=(const ScopedStageTimer&) = delete;

 private:
  StageTimes* times_;
  VoStage stage_;
  std::int64_t start_ns_;
};

}  // namespace uno
