// One measured replay of a recording through a pipeline: per-frame CPU and
// wall time, heap allocations after warm-up, and the estimated trajectory.
#pragma once

#include <cstdint>
#include <vector>

#include "recording.hpp"
#include "replay_pipeline.hpp"
#include "uno/result.hpp"
#include "uno/trajectory.hpp"

namespace uno::bench {

struct ReplayMeasurement {
  std::vector<double> cpu_ms;   // per frame, process CPU time (all threads)
  std::vector<double> wall_ms;  // per frame, steady clock
  double total_wall_s = 0;      // every process() and finish()
  std::uint64_t allocations = 0;     // during frames >= warmup_frames
  std::uint64_t counted_frames = 0;  // frames the allocations were counted over
  Trajectory estimate;               // frames that received a pose
};

// Every buffer the measurement writes is reserved before the first frame, so
// that the bench's own bookkeeping allocates nothing while counting.
Result<ReplayMeasurement> replay(const Recording& recording, pipeline::FrameProcessor& processor, std::size_t warmup_frames);

}  // namespace uno::bench
