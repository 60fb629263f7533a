// Odometry: the facade users program against. Configure once, push frames
// in order, read poses from a PoseSink.
//
//   auto odo = uno::Odometry::create(camera, config);      // allocates everything
//   while (auto frame = source.next()) odo->process(*frame, sink);
//   odo->finish(sink);
//
// process() performs no heap allocation after the first few frames and
// never throws; failures come back as a Status.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>

#include "uno/camera/camera.hpp"
#include "uno/depth_prior.hpp"
#include "uno/expert_usage.hpp"
#include "uno/frame.hpp"
#include "uno/model.hpp"
#include "uno/odometry_config.hpp"
#include "uno/pose_sink.hpp"
#include "uno/result.hpp"
#include "uno/stage_profile.hpp"
#include "uno/stage_thread_hook.hpp"

namespace uno {

// A frame with a pose (with_pose: one line each in a trajectory file) has
// either a real estimate or a placeholder:
//   with_pose = estimated + before_initialisation + predicted.
struct OdometryStats {
  std::uint64_t frames = 0;        // frames pushed
  std::uint64_t with_pose = 0;     // frames that received a pose, real or placeholder
  std::uint64_t without_pose = 0;  // frames reported as kNoEstimate
  std::uint64_t keyframes = 0;
  std::uint64_t reinitialisations = 0;  // tracking lost and recovered
  std::uint64_t predicted = 0;          // frames with a pose from the motion model only (TrackingState::kPredicted)
  std::uint64_t relocalisations = 0;    // tracking resumed from the last tracked frame after a lost frame
  std::uint64_t degraded = 0;           // frames processed with a capacity reached (e.g. features capped)
  // Real estimates: tracked against the map, posed by PnP against it once
  // it exists, or the reference the map was built from.
  std::uint64_t estimated = 0;
  // Placeholders while an initialisation waits for parallax: the frame's
  // rotation at the reference's position (before the first initialisation,
  // the origin), or a reference no map was built from.
  std::uint64_t before_initialisation = 0;
};

// One feature the front-end follows, at the last processed frame.
struct TrackedFeature {
  float u_px = 0, v_px = 0;   // pixel (OpenCV convention: centres at integers)
  bool has_landmark = false;  // triangulated: it constrains the pose
};

// A run with a larger share of its frames predicted only (stats.predicted
// of stats.frames) is reported with a warning: so much of its trajectory
// is extrapolated by the motion model rather than measured that its poses
// should not be trusted as tracked ones.
constexpr double kPredictedShareWarning = 0.10;
inline bool predicted_share_exceeded(const OdometryStats& stats) {
  return static_cast<double>(stats.predicted) > kPredictedShareWarning * static_cast<double>(stats.frames);
}

class Odometry {
 public:
  // depth_prior (optional, not owned, must outlive the Odometry): sampled at
  // every keyframe and fed to the window bundle adjustment (see
  // uno/depth_prior.hpp). nullptr: pure triangulation, as before.
  // thread_hook (optional, not owned, must outlive the Odometry): called on
  // the back-end thread as it starts here (config.threads >= 4), with
  // Stage::kBackend, e.g. to give it real-time priority; never called below
  // 4 threads, where the window solve runs on the caller's thread.
  // model (optional, not owned, must outlive the Odometry: the networks
  // borrow its weights; see uno/model.hpp): runs the mixture of pose
  // experts as config.experts says. nullptr: the geometric pipeline.
  // Images wider than 2048 or taller than 1536 px are refused (kUsage),
  // naming the limit: the front-end's buffers have compile-time sizes
  // (kMaxImageWidth, kMaxImageHeight in src/frontend/frontend_types.hpp).
  static Result<std::unique_ptr<Odometry>> create(const Camera& camera, const OdometryConfig& config,
                                                  DepthPrior* depth_prior = nullptr,
                                                  StageThreadHook* thread_hook = nullptr, const Model* model = nullptr);
  ~Odometry();
  Odometry(const Odometry&) = delete;
  Odometry& operator=(const Odometry&) = delete;

  // Processes one frame. Every frame whose estimate became final is passed
  // to sink in index order, exactly once: frames seen during initialisation
  // get their pose when it succeeds (or kNoEstimate when it cannot give one).
  Status process(const Frame& frame, PoseSink& sink);

  // End of stream: reports the frames still pending.
  Status finish(PoseSink& sink);

  const OdometryStats& stats() const;
  // CPU time per stage so far (see uno/stage_profile.hpp); read it between
  // frames or after finish(), not while a frame is being processed.
  StageProfile stage_profile() const;
  // Copies the tracks of the last processed frame (at most out.size(), in
  // track order) and returns how many; for a live view. Read it between
  // frames, as stage_profile().
  std::size_t tracked_features(std::span<TrackedFeature> out) const;
  // One line on how tracking went (re-initialisations, degeneracies seen).
  std::string summary() const;
  // How often the gate chose each expert, binned by the pairs' motion
  // (empty, pairs() == 0, without a model).
  const ExpertUsage& expert_usage() const;

  class Impl;

 private:
  explicit Odometry(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace uno
