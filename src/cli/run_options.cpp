#include "cli/run_options.hpp"

#include <algorithm>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "cli/args.hpp"
#include "io/input_guard.hpp"
#include "uno/expert_usage.hpp"
#include "uno/tools/odometry_config_io.hpp"

namespace uno::cli {
namespace {

// MAVLink system and component ids are one byte, 0 meaning "broadcast".
constexpr long long kMaxMavlinkId = 255;

const std::vector<OptionSpec> kRunOptions = with_camera_options({
    {"--calib", true},
    {"--out", true},
    {"--format", true},
    {"--max-frames", true},
    {"--threads", true},
    {"--config", true},
    {"--quiet", false},
    {"--stats", false},
    {"--realtime", false},
    {"--depth-prior", true},
    {"--mavlink", true},
    {"--mavlink-system", true},
    {"--mavlink-component", true},
    {"--camera-height", true},
    {"--foxglove", true},
    {"--foxglove-wait", false},
    {"--image-topic", true},
    {"--model", true},
    {"--experts", true},
    {"--learned-experts", true},
    {"--expert-plot", true},
    {"--graph", true},
    {"--graph-samples", true},
});

// --mavlink and its ids, and the refusal to send poses without a scale.
Status parse_mavlink_options(const ParsedArgs& parsed, RunOptions& options) {
  options.mavlink.link = parsed.get("--mavlink").value_or("");
  for (auto [name, id] : {std::pair{"--mavlink-system", &options.mavlink.system_id},
                          std::pair{"--mavlink-component", &options.mavlink.component_id}}) {
    auto text = parsed.get(name);
    if (!text) continue;
    if (options.mavlink.link.empty()) return usage_error(std::string("option '") + name + "' needs --mavlink");
    auto value = parse_integer(name, *text, 1, kMaxMavlinkId);
    if (!value) return value.error();
    *id = static_cast<int>(*value);
  }
  if (auto text = parsed.get("--camera-height")) {
    auto metres = parse_positive("--camera-height", *text);
    if (!metres) return metres.error();
    options.camera_height_m = *metres;
  }
  if (!options.mavlink.link.empty() && !options.camera_height_m) {
    return usage_error(
        "--mavlink refuses to start without a metric scale: monocular odometry measures the path only up to an "
        "unknown scale, and a flight controller fusing such poses as metres would fly on wrong distances and "
        "speeds. Give the scale source: --camera-height M (the camera's height above the ground in metres, for a "
        "camera on a ground vehicle)");
  }
  return ok_status();
}

Status parse_foxglove_options(const ParsedArgs& parsed, RunOptions& options) {
  options.foxglove.listen = parsed.get("--foxglove").value_or("");
  options.foxglove.wait_client = parsed.has("--foxglove-wait");
  if (options.foxglove.wait_client && options.foxglove.listen.empty()) {
    return usage_error("option '--foxglove-wait' needs --foxglove");
  }
  return ok_status();
}

// An integer flag that sets a configuration key: the key's own range
// applies (one range for the flag and the file) to any value an int holds.
Status set_integer_key(const char* option, const std::string& text, const char* key, OdometryConfig* config) {
  auto integer = parse_integer(option, text, 0, std::numeric_limits<int>::max());
  if (!integer) return integer.error();
  OdometryConfigValue value;
  value.type = OdometryConfigValue::Type::kInteger;
  value.integer = static_cast<int>(*integer);
  if (Status s = set_odometry_config_key(key, value, config); !s) {
    return usage_error(std::string("option '") + option + "': " + s.error().message);
  }
  return ok_status();
}

// --graph and --graph-samples go through the configuration's own keys, so
// the flags and the file accept the same values.
Status read_graph_options(const ParsedArgs& parsed, OdometryConfig* config) {
  if (auto policy = parsed.get("--graph")) {
    OdometryConfigValue value;
    value.type = OdometryConfigValue::Type::kText;
    value.text = *policy;
    if (Status s = set_odometry_config_key("graph", value, config); !s) {
      return usage_error("option '--graph' must be chain, dense or gumbel, got '" + *policy + "'");
    }
  }
  if (auto n = parsed.get("--graph-samples")) {
    UNO_TRY(set_integer_key("--graph-samples", *n, "graph_samples", config));
  }
  return ok_status();
}

// The outputs (--out, --expert-plot) never replace an input: the source or
// a file of its dataset, the calibration, the configuration, the prior.
Status refuse_overwriting_inputs(const RunOptions& options, const ParsedArgs& parsed) {
  const std::string inputs[] = {options.source, options.source_options.calib_path, parsed.get("--config").value_or(""),
                                options.depth_prior_dir, options.model_path};
  for (const auto& [path, what] :
       {std::pair{&options.out_path, "--out"}, std::pair{&options.expert_plot_path, "--expert-plot"}}) {
    for (const std::string& input : inputs) UNO_TRY(io::refuse_overwriting_input(*path, input, what));
  }
  return ok_status();
}

}  // namespace

Result<RunOptions> parse_run_options(int argc, const char* const* argv) {
  auto parsed = parse_args(argc, argv, 1, kRunOptions);
  if (!parsed) return parsed.error();
  RunOptions options;
  if (parsed->positional.size() > 1)
    return usage_error("run takes at most one SOURCE, got " + std::to_string(parsed->positional.size()));
  if (!parsed->positional.empty()) options.source = parsed->positional[0];
  options.source_options.calib_path = parsed->get("--calib").value_or("");
  options.source_options.image_topic = parsed->get("--image-topic").value_or("");
  read_camera_options(*parsed, options.source_options);
  options.out_path = parsed->get("--out").value_or("");
  options.quiet = parsed->has("--quiet");
  options.stats = parsed->has("--stats");
  options.realtime = parsed->has("--realtime");
  options.depth_prior_dir = parsed->get("--depth-prior").value_or("");
  options.model_path = parsed->get("--model").value_or("");
  options.expert_plot_path = parsed->get("--expert-plot").value_or("");
  UNO_TRY(check_file_option(*parsed, "--calib"));
  UNO_TRY(check_file_option(*parsed, "--config"));
  UNO_TRY(refuse_overwriting_inputs(options, *parsed));
  UNO_TRY(parse_mavlink_options(*parsed, options));
  UNO_TRY(parse_foxglove_options(*parsed, options));
  if (auto f = parsed->get("--format")) {
    auto format = parse_trajectory_format(*f);
    if (!format) return format.error();
    options.format = *format;
  }
  if (auto config_path = parsed->get("--config")) {
    auto config = load_odometry_config(*config_path);
    if (!config) return config.error();
    options.config = *config;
  }
  if (auto n = parsed->get("--max-frames")) {
    auto count = parse_integer("--max-frames", *n, 0, kNoUpperBound);
    if (!count) return count.error();
    options.max_frames = static_cast<std::uint64_t>(*count);
  }
  if (auto n = parsed->get("--threads")) UNO_TRY(set_integer_key("--threads", *n, "threads", &options.config));
  if (auto mode = parsed->get("--experts")) UNO_TRY(parse_expert_mode(*mode, &options.config.experts));
  if (auto n = parsed->get("--learned-experts")) {
    auto count = parse_integer("--learned-experts", *n, 1, kMaxExperts - 1);
    if (!count) return count.error();
    options.config.learned_experts = static_cast<int>(*count);
  }
  UNO_TRY(read_graph_options(*parsed, &options.config));
  return options;
}

}  // namespace uno::cli
