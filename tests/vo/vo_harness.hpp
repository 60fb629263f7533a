// Runs the odometry over a whole source and collects what the tests judge.
#pragma once

#include <memory>
#include <vector>

#include "uno/frame_source.hpp"
#include "uno/odometry.hpp"
#include "uno/tools/eval.hpp"

namespace uno::test {

class RecordingSink final : public PoseSink {
 public:
  Status write(const PoseEstimate& e) override {
    estimates.push_back(e);
    return ok_status();
  }
  Status flush() override { return ok_status(); }
  std::vector<PoseEstimate> estimates;

  Trajectory trajectory() const {
    Trajectory t;
    for (const auto& e : estimates) {
      if (e.has_pose()) t.push_back({e.t_ns, e.T_world_cam});
    }
    return t;
  }
};

struct VoRun {
  RecordingSink sink;
  OdometryStats stats;
  StageProfile stages{};
  std::string summary;
};

inline Result<VoRun> run_vo(FrameSource& source, const OdometryConfig& config = {}, DepthPrior* depth_prior = nullptr,
                            StageThreadHook* thread_hook = nullptr) {
  auto odometry = Odometry::create(source.camera(), config, depth_prior, thread_hook);
  if (!odometry) return odometry.error();
  VoRun run;
  for (;;) {
    auto frame = source.next();
    if (!frame) return frame.error();
    if (!frame->has_value()) break;
    UNO_TRY((*odometry)->process(**frame, run.sink));
  }
  UNO_TRY((*odometry)->finish(run.sink));
  run.stats = (*odometry)->stats();
  run.stages = (*odometry)->stage_profile();
  run.summary = (*odometry)->summary();
  return run;
}

inline double path_length_m(const Trajectory& t) {
  double length = 0;
  for (std::size_t i = 1; i < t.size(); ++i) {
    length += (t[i].T_world_cam.translation() - t[i - 1].T_world_cam.translation()).norm();
  }
  return length;
}

inline Result<AteStats> ate_sim3(const Trajectory& est, const Trajectory& gt) {
  constexpr TimeNs kMaxDtNs = 1'000'000;  // poses are stamped with the frame times
  return compute_ate(associate_by_time(est, gt, kMaxDtNs), /*with_scale=*/true);
}

}  // namespace uno::test
