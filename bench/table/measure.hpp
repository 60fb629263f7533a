// One row half: decode a sequence, replay it through one pipeline, measure.
// Runs inside the forked child (forked_run.hpp).
#pragma once

#include <cstddef>

#include "run_metrics.hpp"
#include "sequence_list.hpp"

namespace uno::bench {

enum class PipelineKind { kUno, kOpenCvBaseline };
const char* to_string(PipelineKind kind);

struct MeasureOptions {
  std::size_t warmup_frames = 10;  // allocations are counted from this frame on
  std::size_t max_frames = 0;      // 0 = every frame of the sequence
};

RunMetrics measure(const SequenceSpec& spec, PipelineKind kind, const MeasureOptions& options);

}  // namespace uno::bench
