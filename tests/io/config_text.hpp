// An OdometryConfig loaded from YAML text, for the tests of its keys and
// of what the fuzz targets found in them: the text is written to
// config.yaml in `dir` and read back through load_odometry_config.
#pragma once

#include <fstream>
#include <string>

#include "support/test_data.hpp"
#include "uno/tools/odometry_config_io.hpp"

namespace uno::test {

inline Result<OdometryConfig> load_config_text(const ScratchDir& dir, const std::string& text) {
  const std::string path = (dir / "config.yaml").string();
  std::ofstream(path) << text;
  return load_odometry_config(path);
}

}  // namespace uno::test
