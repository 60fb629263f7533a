#include "pipeline/pipeline.hpp"

#include <algorithm>

#include "pipeline/pipeline_capacity.hpp"
#include "pipeline/pipeline_stages.hpp"

namespace uno::pipeline {

Result<PipelineReport> run_pipeline(FrameSource& source, FrameProcessor& processor, PoseSink& sink,
                                    const PipelineOptions& options) {
  if (options.threads < 1) return usage_error("pipeline: threads must be at least 1");
  const int threads = std::min(options.threads, kMaxStageThreads);
  if (threads == 1) return run_inline(source, processor, sink, options);
  return run_threaded(source, processor, sink, options, threads);
}

}  // namespace uno::pipeline
