#include "uno/odometry.hpp"

#include "vo/visual_odometry.hpp"

namespace uno {

class Odometry::Impl {
 public:
  Impl(const Camera& camera, DepthPrior* depth_prior, const Model* model)
      : vo(camera, depth_prior, nullptr, model) {}
  VisualOdometry vo;
};

Result<std::unique_ptr<Odometry>> Odometry::create(const Camera& camera, const OdometryConfig& config,
                                                   DepthPrior* depth_prior, StageThreadHook* thread_hook,
                                                   const Model* model) {
  auto impl = std::make_unique<Impl>(camera, depth_prior, model);
  if (Status s = impl->vo.configure(config, thread_hook); !s) return s.error();
  return std::unique_ptr<Odometry>(new Odometry(std::move(impl)));
}

Odometry::Odometry(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Odometry::~Odometry() = default;

Status Odometry::process(const Frame& frame, PoseSink& sink) { return impl_->vo.process(frame, sink); }
Status Odometry::finish(PoseSink& sink) { return impl_->vo.finish(sink); }
const OdometryStats& Odometry::stats() const { return impl_->vo.stats(); }
std::string Odometry::summary() const { return impl_->vo.summary(); }
const ExpertUsage& Odometry::expert_usage() const { return impl_->vo.expert_usage(); }

}  // namespace uno
