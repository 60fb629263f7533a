// The smallest useful uno program: a synthetic drone flight through the
// public API (uno/tools/synthetic.hpp, uno/odometry.hpp, uno/tools/eval.hpp), the last
// pose printed and the trajectory's ATE checked. Exit 0 when it is sane.
#include <cstdio>
#include <memory>

#include "uno/odometry.hpp"
#include "uno/tools/eval.hpp"
#include "uno/tools/synthetic.hpp"

namespace {

// Keeps every pose uno gives.
class Collect final : public uno::PoseSink {
 public:
  uno::Status write(const uno::PoseEstimate& e) override {
    if (e.has_pose()) poses.push_back({e.t_ns, e.T_world_cam});
    return uno::ok_status();
  }
  uno::Status flush() override { return uno::ok_status(); }
  uno::Trajectory poses;
};

}  // namespace

int main() {
  uno::SyntheticConfig synthetic;
  synthetic.profile = uno::MotionProfile::kDrone;
  synthetic.frames = 40;
  auto sequence = uno::SyntheticSequence::create(synthetic);
  if (!sequence) {
    std::fprintf(stderr, "synthetic: %s\n", sequence.error().message.c_str());
    return 1;
  }
  auto odometry = uno::Odometry::create((*sequence)->camera(), uno::OdometryConfig{});
  if (!odometry) {
    std::fprintf(stderr, "odometry: %s\n", odometry.error().message.c_str());
    return 1;
  }
  Collect sink;
  for (;;) {
    auto frame = (*sequence)->next();
    if (!frame) {
      std::fprintf(stderr, "frame: %s\n", frame.error().message.c_str());
      return 1;
    }
    if (!*frame) break;
    if (uno::Status s = (*odometry)->process(**frame, sink); !s) {
      std::fprintf(stderr, "process: %s\n", s.error().message.c_str());
      return 1;
    }
  }
  if (uno::Status s = (*odometry)->finish(sink); !s) return 1;

  if (sink.poses.size() < 20) {
    std::fprintf(stderr, "only %zu of %d frames have a pose\n", sink.poses.size(), synthetic.frames);
    return 1;
  }
  const uno::Vec3 t = sink.poses.back().T_world_cam.translation();
  std::printf("%zu poses, last t = (%.4f, %.4f, %.4f)\n", sink.poses.size(), t.x(), t.y(), t.z());
  auto ate = uno::compute_ate(uno::associate_by_time(sink.poses, (*sequence)->groundtruth(), 1'000'000), true);
  if (!ate) {
    std::fprintf(stderr, "ate: %s\n", ate.error().message.c_str());
    return 1;
  }
  std::printf("%s\n", uno::ate_summary_line(*ate, true).c_str());
  return ate->rmse_m < 0.05 ? 0 : 1;
}
