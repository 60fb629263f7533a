// Dataset folders as FrameSources, the layout detected from the contents:
//   shared: images/, times.txt, calib.txt, [groundtruth.txt]   (../shared/data)
//   tum:    rgb.txt, rgb/, [groundtruth.txt]; calibration from --calib or the
//           published fr1/fr2/fr3 intrinsics when the folder name says which
//   euroc:  mav0/cam0/data.csv, mav0/cam0/data/, mav0/cam0/sensor.yaml,
//           [mav0/state_groundtruth_estimate0/data.csv]
//   kitti:  image_0/, times.txt, calib.txt (P0), [poses file]
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "uno/frame_source.hpp"
#include "uno/result.hpp"
#include "uno/trajectory.hpp"

namespace uno {

enum class DatasetLayout { kShared, kTum, kEuroc, kKitti };
const char* to_string(DatasetLayout layout);

struct DatasetOptions {
  std::string calib_path;   // overrides the folder's own calibration when set
  std::string kitti_poses;  // KITTI: poses file (default: poses.txt or ../poses/NN.txt)
};

struct Dataset {
  DatasetLayout layout = DatasetLayout::kShared;
  std::unique_ptr<FrameSource> source;
  // Camera-to-world ground truth in the camera frame (EuRoC's body poses are
  // already multiplied by T_BS), when the folder has it.
  std::optional<Trajectory> groundtruth;
  std::string groundtruth_path;
};

// Detects the layout; errors name the missing or malformed file and line.
Result<Dataset> open_dataset(const std::string& dir, const DatasetOptions& options = {});

// True if dir looks like any supported dataset layout (used by the CLI to
// tell a dataset from a replay log or a device).
bool looks_like_dataset(const std::string& dir);

}  // namespace uno
