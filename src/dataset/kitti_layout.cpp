// KITTI odometry: image_0/NNNNNN.png, times.txt (seconds, one per image),
// calib.txt (P0; the image size comes from the first image), optional
// poses (12 numbers per line, cam0-to-world, one per image, no times).
#include "dataset/dataset_parts.hpp"
#include "dataset/layout_readers.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno::dataset {
namespace {

namespace fs = std::filesystem;

bool file_exists(const fs::path& path) {
  std::error_code ec;
  return fs::exists(path, ec);
}

// options.kitti_poses, else DIR/poses.txt, else the devkit's
// DIR/../../poses/<seq>.txt for DIR = .../sequences/<seq>; empty if none.
Result<fs::path> find_poses_file(const fs::path& dir, const DatasetOptions& options) {
  if (!options.kitti_poses.empty()) {
    if (!file_exists(options.kitti_poses)) return input_error("missing poses file " + options.kitti_poses);
    return fs::path(options.kitti_poses);
  }
  if (file_exists(dir / "poses.txt")) return dir / "poses.txt";
  if (dir.parent_path().filename() == "sequences") {
    const auto devkit_poses = dir.parent_path().parent_path() / "poses" / (dir.filename().string() + ".txt");
    if (file_exists(devkit_poses)) return devkit_poses;
  }
  return fs::path();
}

// KITTI poses carry no times: they take the frames' (times.txt), pose i for frame i.
Result<Trajectory> read_kitti_groundtruth(const fs::path& poses_path, const std::vector<ImageEntry>& frames) {
  auto trajectory = read_trajectory(poses_path.string(), TrajectoryFormat::kKitti);
  if (!trajectory) return trajectory.error();
  if (trajectory->size() != frames.size()) {
    return input_error(poses_path.string() + " has " + std::to_string(trajectory->size()) +
                       " poses but the sequence has " + std::to_string(frames.size()) + " frames (one pose per frame)");
  }
  for (std::size_t i = 0; i < frames.size(); ++i) (*trajectory)[i].t_ns = frames[i].t_ns;
  return trajectory;
}

Result<Camera> kitti_camera(const fs::path& dir, const DatasetOptions& options, const std::string& first_image) {
  auto camera_override = calibration_override(options, first_image);
  if (!camera_override) return camera_override.error();
  if (*camera_override) return **camera_override;
  auto size = image_size_of(first_image);
  if (!size) return size.error();
  return load_calibration_file(dir / "calib.txt", *size);
}

}  // namespace

Result<Dataset> open_kitti_layout(const fs::path& dir, const DatasetOptions& options) {
  const auto image_dir = dir / "image_0";
  const auto times_path = dir / "times.txt";
  auto frames = read_timed_image_folder(image_dir, times_path);
  if (!frames) return frames.error();
  auto camera = kitti_camera(dir, options, frames->front().path);
  if (!camera) return camera.error();
  auto poses_path = find_poses_file(dir, options);
  if (!poses_path) return poses_path.error();

  std::optional<Trajectory> groundtruth;
  if (!poses_path->empty()) {
    auto poses = read_kitti_groundtruth(*poses_path, *frames);
    if (!poses) return poses.error();
    groundtruth = std::move(*poses);
  }
  auto dataset = make_dataset(DatasetLayout::kKitti, dir, *camera, std::move(*frames));
  if (!dataset) return dataset.error();
  if (groundtruth) {
    dataset->groundtruth = std::move(*groundtruth);
    dataset->groundtruth_path = poses_path->string();
  }
  return dataset;
}

}  // namespace uno::dataset
