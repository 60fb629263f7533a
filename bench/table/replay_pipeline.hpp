// What uno_bench replays a recording through: uno's Odometry facade or the
// OpenCV baseline, both behind the pipeline's FrameProcessor (what `uno run`
// runs in its VO stage), so that both are measured by the same loop
// (replay.cpp).
#pragma once

#include <memory>

#include "pipeline/frame_processor.hpp"
#include "uno/camera/camera.hpp"
#include "uno/result.hpp"
#include "uno/stage_profile.hpp"

namespace uno::bench {

// uno::Odometry with the default configuration, single-threaded.
Result<std::unique_ptr<pipeline::FrameProcessor>> make_uno_pipeline(const Camera& camera);

// The per-stage CPU time of a pipeline made by make_uno_pipeline; false
// (nothing written) for any other processor.
bool uno_stage_profile(const pipeline::FrameProcessor& processor, StageProfile* out);

// The classic OpenCV pipeline (opencv_baseline.cpp), or a usage error saying
// why it was not built (baseline_unavailable.cpp).
Result<std::unique_ptr<pipeline::FrameProcessor>> make_baseline_pipeline(const Camera& camera);
bool baseline_built();
const char* baseline_unavailable_reason();

}  // namespace uno::bench
