// A program that links the estimator (libuno.a) alone, as a board build
// does: a pinhole camera, an Odometry and a few frames of a drifting
// texture. tests/link/check_estimator_link.cmake reads its link map.
#include <cstdint>
#include <cstdio>
#include <vector>

#include "uno/camera/camera.hpp"
#include "uno/odometry.hpp"

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kFrames = 8;

class CountPoses final : public uno::PoseSink {
 public:
  uno::Status write(const uno::PoseEstimate&) override {
    ++count;
    return uno::ok_status();
  }
  uno::Status flush() override { return uno::ok_status(); }
  int count = 0;
};

// A texture with corners, shifted by `shift_px` to the right.
void render(int shift_px, std::vector<std::uint8_t>* pixels) {
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int u = x - shift_px;
      // Unsigned products: they wrap, where int ones would overflow (UBSan).
      const unsigned hash = static_cast<unsigned>(u / 8) * 73856093u ^ static_cast<unsigned>(y / 8) * 19349663u;
      (*pixels)[static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)] = static_cast<std::uint8_t>(hash %
                                                                                                                251);
    }
  }
}

}  // namespace

int main() {
  uno::CameraIntrinsics k;
  k.fx = k.fy = 300.0;
  k.cx = kWidth / 2.0;
  k.cy = kHeight / 2.0;
  k.width = kWidth;
  k.height = kHeight;
  auto camera = uno::Camera::create(k);
  if (!camera) return 1;
  auto odometry = uno::Odometry::create(*camera, uno::OdometryConfig{});
  if (!odometry) return 1;
  CountPoses sink;
  std::vector<std::uint8_t> pixels(static_cast<std::size_t>(kWidth) * kHeight);
  for (int i = 0; i < kFrames; ++i) {
    render(i, &pixels);
    uno::Frame frame;
    frame.index = static_cast<std::uint64_t>(i);
    frame.t_ns = static_cast<uno::TimeNs>(i) * 33'000'000;
    frame.image = {pixels.data(), kWidth, kHeight, kWidth};
    if (!(*odometry)->process(frame, sink)) return 1;
  }
  if (!(*odometry)->finish(sink)) return 1;
  std::printf("%d of %d frames reported\n", sink.count, kFrames);
  return sink.count == kFrames ? 0 : 1;
}
