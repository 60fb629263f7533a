// focal_check DATASET_DIR [--views N]: how well the dataset's focal length
// agrees with its images and ground-truth poses (eval/focal_consistency.hpp).
// Prints the reprojection RMS over focal scales 0.97 .. 1.03 and the scale
// the images prefer. Exit codes as the CLI's: 2 usage, 3 input.
#include <cstdio>
#include <cstdlib>
#include <string>

#include "eval/focal_consistency.hpp"
#include "uno/tools/dataset.hpp"

namespace {

constexpr uno::TimeNs kMaxPoseGapNs = 5'000'000;  // a ground-truth pose this close to the frame is its pose

// The ground-truth pose stamped within kMaxPoseGapNs of t_ns (both ascend).
const uno::StampedPose* pose_at(const uno::Trajectory& gt, uno::TimeNs t_ns, std::size_t* cursor) {
  while (*cursor + 1 < gt.size() && gt[*cursor + 1].t_ns <= t_ns) ++*cursor;
  for (std::size_t i = *cursor; i < gt.size() && i <= *cursor + 1; ++i) {
    if (std::llabs(gt[i].t_ns - t_ns) <= kMaxPoseGapNs) return &gt[i];
  }
  return nullptr;
}

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "focal_check: %s\n", message.c_str());
  return code;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h")) {
    std::printf(
        "usage: focal_check DATASET_DIR [--views N]\n"
        "  the focal length the dataset's images and ground truth agree on, against its calibration\n");
    return 0;
  }
  if (argc != 2 && !(argc == 4 && std::string(argv[2]) == "--views")) {
    return fail(2, "usage: focal_check DATASET_DIR [--views N]");
  }
  uno::FocalScanOptions options;
  if (argc == 4) options.views = std::atoi(argv[3]);
  uno::Result<uno::Dataset> dataset = uno::open_dataset(argv[1]);
  if (!dataset.ok()) return fail(3, dataset.error().message);
  if (!dataset->groundtruth) return fail(3, std::string(argv[1]) + " has no ground truth");
  const uno::Camera& camera = dataset->source->camera();
  uno::FocalConsistency check(camera);
  if (const uno::Status s = check.configure(options); !s.ok()) return fail(2, s.error().message);
  std::size_t cursor = 0;
  int frames = 0;
  for (;;) {
    uno::Result<std::optional<uno::Frame>> frame = dataset->source->next();
    if (!frame.ok()) return fail(3, frame.error().message);
    if (!*frame) break;
    const uno::StampedPose* pose = pose_at(*dataset->groundtruth, (*frame)->t_ns, &cursor);
    if (pose == nullptr) return fail(3, "frame " + std::to_string((*frame)->index) + " has no ground-truth pose");
    if (const uno::Status s = check.add_frame((*frame)->image, pose->T_world_cam); !s.ok()) return fail(3, s.error().message);
    ++frames;
  }
  const uno::FocalScan scan = check.scan();
  const double fx = camera.intrinsics().fx;
  std::printf("%s: %d frames, %d batches of %d views, %d tracks, %d observations\n", argv[1], frames, scan.batches,
              options.views + 1, scan.tracks, scan.observations);
  std::printf("%8s %10s %10s\n", "scale", "fx", "rms_px");
  for (int s = 0; s < uno::kFocalScanSteps; ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    std::printf("%8.3f %10.2f %10.4f\n", scan.scale[i], fx * scan.scale[i], scan.rms_px[i]);
  }
  if (!scan.observable) {
    std::printf("flat: the sequence does not constrain the focal length (too little rotation)\n");
    return 0;
  }
  std::printf("best scale %.4f (fx %.2f; calibrated %.2f)\n", scan.best_scale, fx * scan.best_scale, fx);
  return 0;
}
