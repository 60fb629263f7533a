// The options of `uno run`: what the command line says, parsed and checked
// before anything opens (a bad flag is exit 2 with the flag named).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "cli/camera_source.hpp"
#include "cli/foxglove_output.hpp"
#include "cli/mavlink_output.hpp"
#include "uno/odometry_config.hpp"
#include "uno/result.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno::cli {

struct RunOptions {
  std::string source;
  SourceOptions source_options;
  std::string out_path;
  TrajectoryFormat format = TrajectoryFormat::kTum;
  std::optional<std::uint64_t> max_frames;
  OdometryConfig config;
  std::string depth_prior_dir;   // empty or "none": no prior; "learned": the model's depth network; else a folder
  std::string model_path;        // empty: the embedded default model, if the build has one
  std::string expert_plot_path;  // empty: no plot
  bool quiet = false;
  bool stats = false;                     // the full per-stage latency table
  bool realtime = false;                  // SCHED_FIFO, affinity, mlockall (platform/realtime), soft-failing
  MavlinkOptions mavlink;                 // link empty: no --mavlink
  std::optional<double> camera_height_m;  // --camera-height: the scale source
  FoxgloveOptions foxglove;               // listen empty: no --foxglove
};

Result<RunOptions> parse_run_options(int argc, const char* const* argv);

}  // namespace uno::cli
