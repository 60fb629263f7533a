// Reads OdometryConfig from YAML with OpenCV core's FileStorage. This runs
// once at configuration time, so catching cv::Exception here is fine: it
// never reaches the real-time path.
#include "uno/odometry_config.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include <opencv2/core.hpp>

namespace uno {
namespace {

struct IntKey {
  const char* name;
  int OdometryConfig::*member;
  int min_value;
  int max_value;
};

// Bounds keep a configuration from asking for more than the compile-time
// capacities; the front-end checks them again when it allocates.
constexpr IntKey kIntKeys[] = {
    {"max_features", &OdometryConfig::max_features, 16, 2048},
    {"pyramid_levels", &OdometryConfig::pyramid_levels, 1, 6},
    {"grid_cell_px", &OdometryConfig::grid_cell_px, 8, 256},
    {"threads", &OdometryConfig::threads, 1, 64},
};

// Beyond this the prior would drown the reprojection terms entirely.
constexpr double kMaxDepthPriorWeight = 1000.0;

Status read_bool(const cv::FileNode& node, const std::string& path, bool* value) {
  // FileStorage hands YAML's true/false over as strings.
  const std::string text = node.isString() ? static_cast<std::string>(node) : std::string();
  if (node.isInt() && (static_cast<int>(node) == 0 || static_cast<int>(node) == 1)) {
    *value = static_cast<int>(node) == 1;
  } else if (text == "true" || text == "false") {
    *value = text == "true";
  } else {
    return usage_error(path + ": '" + node.name() + "' must be true or false");
  }
  return ok_status();
}

Status read_key(const cv::FileNode& node, const std::string& path, OdometryConfig* config) {
  const std::string key = node.name();
  if (key == "ransac_seed") {
    if (!node.isInt() && !node.isReal()) return usage_error(path + ": 'ransac_seed' must be an integer");
    config->ransac_seed = static_cast<std::uint64_t>(static_cast<double>(node));
    return ok_status();
  }
  if (key == "bundle_adjustment") return read_bool(node, path, &config->bundle_adjustment);
  if (key == "marginalise_keyframes") return read_bool(node, path, &config->marginalise_keyframes);
  if (key == "affine_refinement") return read_bool(node, path, &config->affine_refinement);
  if (key == "depth_prior_one_map") return read_bool(node, path, &config->depth_prior_one_map);
  if (key == "depth_prior_weight") {
    if (!node.isInt() && !node.isReal()) return usage_error(path + ": 'depth_prior_weight' must be a number");
    const double value = static_cast<double>(node);
    if (!(value >= 0.0 && value <= kMaxDepthPriorWeight)) {
      return usage_error(path + ": 'depth_prior_weight' = " + std::to_string(value) + " is outside [0, " +
                         std::to_string(static_cast<int>(kMaxDepthPriorWeight)) + "]");
    }
    config->depth_prior_weight = value;
    return ok_status();
  }
  for (const IntKey& k : kIntKeys) {
    if (key != k.name) continue;
    if (!node.isInt()) return usage_error(path + ": '" + key + "' must be an integer");
    const int value = static_cast<int>(node);
    if (value < k.min_value || value > k.max_value) {
      return usage_error(path + ": '" + key + "' = " + std::to_string(value) + " is outside [" +
                         std::to_string(k.min_value) + ", " + std::to_string(k.max_value) + "]");
    }
    config->*k.member = value;
    return ok_status();
  }
  return usage_error(path + ": unknown key '" + key + "'");
}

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

}  // namespace

Result<OdometryConfig> load_odometry_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) return usage_error("cannot open config file '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  std::string yaml = strip_comments(text.str());
  // FileStorage wants the YAML directive; hand-written configs rarely have it.
  if (yaml.rfind("%YAML", 0) != 0) yaml = "%YAML:1.0\n---\n" + yaml;

  OdometryConfig config;
  try {
    cv::FileStorage fs(yaml, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    if (!fs.isOpened()) return usage_error(path + ": not a YAML mapping");
    const cv::FileNode root = fs.root();
    if (!root.isMap() && !root.empty()) return usage_error(path + ": expected 'key: value' lines");
    for (const cv::FileNode& node : root) {
      if (Status s = read_key(node, path, &config); !s) return s.error();
    }
  } catch (const cv::Exception& e) {
    return usage_error(path + ": YAML error: " + e.msg);
  }
  return config;
}

}  // namespace uno
