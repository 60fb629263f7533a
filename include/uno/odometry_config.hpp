// OdometryConfig: every tunable of the pipeline with its default. Loaded
// from a YAML file (uno run --config FILE) whose keys are the member names;
// unknown keys are an error so that typos do not pass silently.
#pragma once

#include <cstdint>
#include <string>

#include "uno/result.hpp"

namespace uno {

struct OdometryConfig {
  int max_features = 400;         // tracked corners per frame (capacity-bounded)
  int pyramid_levels = 4;         // KLT pyramid depth
  int grid_cell_px = 32;          // corner detection grid cell size
  std::uint64_t ransac_seed = 0x5eed;  // every RANSAC draws from a PRNG seeded by this and the frame index
  int threads = 1;                // pipeline worker threads (results do not depend on it)
  bool bundle_adjustment = true;  // sliding-window BA over the keyframes (false: front-end poses only)
};

Result<OdometryConfig> load_odometry_config(const std::string& path);

}  // namespace uno
