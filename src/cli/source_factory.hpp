// Turns the SOURCE argument of `uno run` into a FrameSource:
//   (none)                the embedded default: a built-in synthetic sequence
//   synthetic:PROFILE     a synthetic sequence (car | drone | handheld)
//   DIR                   a dataset folder (shared, TUM, EuRoC or KITTI layout)
//   FILE                  a replay log (.unolog), told by its extension or its
//                         magic bytes
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "uno/frame_source.hpp"
#include "uno/result.hpp"
#include "uno/trajectory.hpp"

namespace uno::cli {

struct SourceOptions {
  std::string calib_path;  // overrides the dataset's or the replay log's calibration
};

struct OpenedSource {
  std::unique_ptr<FrameSource> source;
  std::optional<Trajectory> groundtruth;
};

Result<OpenedSource> open_source(const std::string& spec, const SourceOptions& options);

}  // namespace uno::cli
