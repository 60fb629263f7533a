// The YAML reader of OdometryConfig: the file through io::YamlFile, each
// key handed to the estimator's set_odometry_config_key. Configuration time
// only, never the real-time path.
#include <fstream>
#include <sstream>

#include "io/yaml_file.hpp"
#include "uno/tools/odometry_config_io.hpp"

namespace uno {
namespace {

// Removes YAML comments: from a '#' at the start of a line or after white
// space, outside quotes, to the end of the line. OpenCV 4.6's FileStorage
// keeps a comment after a plain string as part of the value ("true    #
// ..."), or reads it as a nested mapping when the comment has a colon in it;
// after numbers it drops them. Stripping them first treats every key alike.
std::string strip_comments(const std::string& yaml) {
  std::string out;
  out.reserve(yaml.size());
  char quote = 0;
  bool in_comment = false;
  char previous = '\n';
  for (const char c : yaml) {
    if (c == '\n') {
      in_comment = false;
      quote = 0;
    } else if (in_comment) {
      continue;
    } else if (quote != 0) {
      if (c == quote) quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#' && (previous == '\n' || previous == ' ' || previous == '\t')) {
      in_comment = true;
      continue;
    }
    out.push_back(c);
    previous = c;
  }
  return out;
}

OdometryConfigValue typed_value(const cv::FileNode& node) {
  OdometryConfigValue value;
  if (node.isInt()) {
    value.type = OdometryConfigValue::Type::kInteger;
    value.integer = static_cast<int>(node);
  } else if (node.isReal()) {
    value.type = OdometryConfigValue::Type::kReal;
    value.real = static_cast<double>(node);
  } else if (node.isString()) {
    value.type = OdometryConfigValue::Type::kText;
    value.text = static_cast<std::string>(node);
  }
  return value;
}

}  // namespace

Result<OdometryConfig> load_odometry_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) return usage_error("cannot open config file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();

  io::YamlFile file;
  // A file that does not parse is the user's to fix, like a bad value.
  if (Status s = file.parse(path, strip_comments(text.str())); !s) return usage_error(s.error().message);
  const cv::FileNode root = file.root();
  if (!root.isMap() && !root.empty()) return usage_error(path + ": expected 'key: value' lines");
  OdometryConfig config;
  for (const cv::FileNode& node : root) {
    if (Status s = set_odometry_config_key(node.name(), typed_value(node), &config); !s) {
      return usage_error(path + ": " + s.error().message);
    }
  }
  return config;
}

}  // namespace uno
