// Per-stage latency of a pipeline run, and how the CLI prints it.
#pragma once

#include <string>

#include "pipeline/latency_histogram.hpp"

namespace uno::pipeline {

struct PipelineLatency {
  LatencyHistogram slot_wait;   // capture waiting for a free frame slot (threaded replay only)
  LatencyHistogram capture;     // source next() (decode, or the camera's wait) + copy into the slot
  LatencyHistogram vo;          // FrameProcessor::process, per frame
  LatencyHistogram output;      // PoseSink::write, per estimate
  LatencyHistogram end_to_end;  // capture start of a frame -> its estimates written
};

// "p50/p99/max" of one histogram, in ms with two decimals.
std::string latency_ms_triple(const LatencyHistogram& histogram);

// One line: p50/p99/max in ms of each stage, e.g.
//   latency ms p50/p99/max: capture 0.41/0.80/1.20  vo 3.10/9.80/12.00  ...
std::string latency_summary_line(const PipelineLatency& latency);

// --stats: one row per stage with samples, p50, p90, p99, max and mean.
std::string latency_table(const PipelineLatency& latency);

}  // namespace uno::pipeline
