// Linked instead of opencv_baseline.cpp when CMake did not find OpenCV's
// video, calib3d and features2d modules; UNO_BENCH_BASELINE_MISSING says why.
#include "replay_pipeline.hpp"

namespace uno::bench {

bool baseline_built() { return false; }
const char* baseline_unavailable_reason() { return UNO_BENCH_BASELINE_MISSING; }

Result<std::unique_ptr<pipeline::FrameProcessor>> make_baseline_pipeline(const Camera&) {
  return usage_error(std::string("OpenCV baseline not built: ") + UNO_BENCH_BASELINE_MISSING);
}

}  // namespace uno::bench
