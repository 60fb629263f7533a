#include <memory>

#include "replay_pipeline.hpp"
#include "uno/odometry.hpp"

namespace uno::bench {
namespace {

class UnoPipeline final : public pipeline::FrameProcessor {
 public:
  explicit UnoPipeline(std::unique_ptr<Odometry> odometry) : odometry_(std::move(odometry)) {}
  Status process(const Frame& frame, PoseSink& sink) override { return odometry_->process(frame, sink); }
  Status finish(PoseSink& sink) override { return odometry_->finish(sink); }
  StageProfile stage_profile() const { return odometry_->stage_profile(); }

 private:
  std::unique_ptr<Odometry> odometry_;
};

}  // namespace

Result<std::unique_ptr<pipeline::FrameProcessor>> make_uno_pipeline(const Camera& camera) {
  OdometryConfig config;  // the defaults `uno run` uses
  config.threads = 1;     // the table reports single-threaded cost
  auto odometry = Odometry::create(camera, config);
  if (!odometry.ok()) return odometry.error();
  return std::unique_ptr<pipeline::FrameProcessor>(std::make_unique<UnoPipeline>(std::move(*odometry)));
}

bool uno_stage_profile(const pipeline::FrameProcessor& processor, StageProfile* out) {
  const auto* uno = dynamic_cast<const UnoPipeline*>(&processor);
  if (uno == nullptr) return false;
  *out = uno->stage_profile();
  return true;
}

}  // namespace uno::bench
