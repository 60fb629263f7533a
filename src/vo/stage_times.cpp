#include "vo/stage_times.hpp"

#include <ctime>

namespace uno {
namespace {

constexpr double kMsPerNs = 1e-6;

double ms(std::int64_t ns) { return static_cast<double>(ns) * kMsPerNs; }

}  // namespace

const char* to_string(VoStage stage) {
  switch (stage) {
    case VoStage::kPyramid: return "pyramid";
    case VoStage::kKlt: return "klt";
    case VoStage::kAffineRefinement: return "affine_refinement";
    case VoStage::kCorners: return "corners";
    case VoStage::kTemplates: return "templates";
    case VoStage::kInitialisation: return "initialisation";
    case VoStage::kPnp: return "pnp";
    case VoStage::kTriangulation: return "triangulation";
    case VoStage::kBundleSolve: return "bundle_solve";
    case VoStage::kDepthPrior: return "depth_prior";
  }
  return "unknown";
}

std::int64_t thread_cpu_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

StageProfile StageTimes::profile() const {
  StageProfile out{};
  for (std::size_t s = 0; s < histograms_.size(); ++s) {
    const pipeline::LatencyHistogram& h = histograms_[s];
    out[s] = StageTiming{h.count(), ms(h.quantile_ns(0.50)), ms(h.quantile_ns(0.99)), ms(h.max_ns()),
                         h.mean_ns() * kMsPerNs * static_cast<double>(h.count())};
  }
  return out;
}

}  // namespace uno
