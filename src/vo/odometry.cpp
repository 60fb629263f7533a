#include "uno/odometry.hpp"

#include <algorithm>
#include <string>

#include "frontend/frontend_types.hpp"
#include "frontend/image_pyramid.hpp"
#include "vo/visual_odometry.hpp"

namespace uno {
namespace {

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

// The front-end's buffers have compile-time sizes; say so before anything
// is configured, and what to do, rather than let the pyramid refuse.
Status check_image_size_limit(int w, int h) {
  if (w <= kMaxImageWidth && h <= kMaxImageHeight) return ok_status();
  std::string advice = "scale the images down (and fx, fy, cx, cy by the same factor)";
  if (h <= kMaxImageWidth && w <= kMaxImageHeight) {
    advice = "rotate them to landscape (" + size_text(h, w) + " fits, with the calibration rotated alike), or " +
             advice;
  }
  return usage_error("images of " + size_text(w, h) + " are larger than uno supports, " +
                     size_text(kMaxImageWidth, kMaxImageHeight) +
                     " (its buffers are sized at compile time, uno/odometry.hpp): " + advice);
}

// Every pyramid level must hold a tracking patch.
Status check_image_size(const Camera& camera, int pyramid_levels) {
  const int w = camera.width();
  const int h = camera.height();
  UNO_TRY(check_image_size_limit(w, h));
  const int min_side = min_pyramid_image_side_px(std::max(pyramid_levels, 1));
  if (std::min(w, h) >= min_side) return ok_status();
  const bool fewer_levels = std::min(w, h) >= kMinPyramidLevelSidePx;
  return usage_error("images of " + size_text(w, h) + " are smaller than uno supports: at least " +
                     size_text(min_side, min_side) + " with " + std::to_string(pyramid_levels) + " pyramid levels" +
                     (fewer_levels ? " (fewer levels: `pyramid_levels` in --config)" : ""));
}

}  // namespace

class Odometry::Impl {
 public:
  Impl(const Camera& camera, DepthPrior* depth_prior, const Model* model)
      : vo(camera, depth_prior, nullptr, nullptr, model) {}
  VisualOdometry vo;
};

Result<std::unique_ptr<Odometry>> Odometry::create(const Camera& camera, const OdometryConfig& config,
                                                   DepthPrior* depth_prior, StageThreadHook* thread_hook,
                                                   const Model* model) {
  UNO_TRY(check_image_size(camera, config.pyramid_levels));
  auto impl = std::make_unique<Impl>(camera, depth_prior, model);
  if (Status s = impl->vo.configure(config, thread_hook); !s) return s.error();
  return std::unique_ptr<Odometry>(new Odometry(std::move(impl)));
}

Odometry::Odometry(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
Odometry::~Odometry() = default;

Status Odometry::process(const Frame& frame, PoseSink& sink) { return impl_->vo.process(frame, sink); }
Status Odometry::finish(PoseSink& sink) { return impl_->vo.finish(sink); }
const OdometryStats& Odometry::stats() const { return impl_->vo.stats(); }
StageProfile Odometry::stage_profile() const { return impl_->vo.stage_profile(); }
std::size_t Odometry::tracked_features(std::span<TrackedFeature> out) const {
  const TrackSet& tracks = impl_->vo.tracks();
  const auto uv_px = tracks.uv_px();
  const std::size_t n = std::min(out.size(), uv_px.size());
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = {uv_px[i].x(), uv_px[i].y(), tracks.has_point(static_cast<int>(i))};
  }
  return n;
}
std::string Odometry::summary() const { return impl_->vo.summary(); }
const ExpertUsage& Odometry::expert_usage() const { return impl_->vo.expert_usage(); }

}  // namespace uno
