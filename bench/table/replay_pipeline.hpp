// What uno_bench replays a recording through: uno's Odometry facade or the
// OpenCV baseline, behind one interface so that both are measured by the
// same loop (replay.cpp).
#pragma once

#include <memory>

#include "uno/camera/camera.hpp"
#include "uno/frame.hpp"
#include "uno/pose_sink.hpp"
#include "uno/result.hpp"

namespace uno::bench {

class ReplayPipeline {
 public:
  virtual ~ReplayPipeline() = default;
  virtual Status process(const Frame& frame, PoseSink& sink) = 0;
  virtual Status finish(PoseSink& sink) = 0;
};

// uno::Odometry with the default configuration, single-threaded.
Result<std::unique_ptr<ReplayPipeline>> make_uno_pipeline(const Camera& camera);

// The classic OpenCV pipeline (opencv_baseline.cpp), or a usage error saying
// why it was not built (baseline_unavailable.cpp).
Result<std::unique_ptr<ReplayPipeline>> make_baseline_pipeline(const Camera& camera);
bool baseline_built();
const char* baseline_unavailable_reason();

}  // namespace uno::bench
