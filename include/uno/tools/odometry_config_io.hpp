// OdometryConfig from a YAML file of "key: value" lines whose keys are the
// member names (uno/odometry_config.hpp checks each key and value). Every
// failure is kUsage naming the file ("PATH: 'threads' = 99 is outside
// [1, 64]").
#pragma once

#include <string>

#include "uno/odometry_config.hpp"
#include "uno/result.hpp"

namespace uno {

Result<OdometryConfig> load_odometry_config(const std::string& path);

}  // namespace uno
