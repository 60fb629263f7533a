// The YAML reader of OdometryConfig: the file through io::YamlFile, each
// key handed to the estimator's set_odometry_config_key. Configuration time
// only, never the real-time path.
#include <fstream>
#include <limits>
#include <sstream>

#include "io/c_file.hpp"
#include "io/text_lines.hpp"
#include "io/yaml_file.hpp"
#include "uno/tools/odometry_config_io.hpp"

namespace uno {
namespace {

OdometryConfigValue typed_value(const io::YamlNode& node) {
  OdometryConfigValue value;
  if (node.is_integer() && node.integer() >= std::numeric_limits<int>::min() &&
      node.integer() <= std::numeric_limits<int>::max()) {
    value.type = OdometryConfigValue::Type::kInteger;
    value.integer = static_cast<int>(node.integer());
  } else if (node.is_number()) {
    // An integer beyond int is a real here: an int key refuses it instead
    // of taking its low bits, ransac_seed takes it whole.
    value.type = OdometryConfigValue::Type::kReal;
    value.real = node.number();
  } else if (node.is_string()) {
    value.type = OdometryConfigValue::Type::kText;
    value.text = node.text();
  }
  return value;
}

}  // namespace

Result<OdometryConfig> load_odometry_config(const std::string& path) {
  if (const std::string why = io::regular_file_problem(path); !why.empty()) {
    return usage_error(path + ": " + why + " (--config names a YAML file)");
  }
  std::ifstream in(path);
  if (!in) return usage_error("cannot open config file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();

  io::YamlFile file;
  // A file that does not parse is the user's to fix, like a bad value.
  if (Status s = file.parse(path, text.str()); !s) return usage_error(s.error().message);
  const io::YamlNode root = file.root();
  OdometryConfig config;
  for (std::size_t i = 0; i < root.size(); ++i) {
    const io::YamlNode node = root[i];
    if (Status s = set_odometry_config_key(node.key(), typed_value(node), &config); !s) {
      return usage_error(io::location(path, node.line()) + s.error().message);
    }
  }
  return config;
}

}  // namespace uno
