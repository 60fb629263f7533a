#include "bench_options.hpp"

#include <charconv>
#include <string_view>

namespace uno::bench {
namespace {

Result<std::size_t> parse_count(std::string_view flag, std::string_view text) {
  std::size_t value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc{} || end != text.data() + text.size()) {
    return usage_error(std::string(flag) + ": expected a non-negative integer, got '" + std::string(text) + "'");
  }
  return value;
}

}  // namespace

Result<BenchOptions> parse_bench_options(int argc, char** argv) {
  BenchOptions options;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    const bool has_value = i + 1 < argc;
    auto value = [&]() -> std::string_view { return argv[++i]; };
    if (arg == "--help" || arg == "-h") {
      options.help = true;
    } else if (arg == "--no-baseline") {
      options.baseline = false;
    } else if (!has_value) {
      return usage_error(std::string(arg) + (arg.starts_with("--") ? ": missing value" : ": unknown argument"));
    } else if (arg == "--json") {
      options.json_path = value();
    } else if (arg == "--csv") {
      options.csv_path = value();
    } else if (arg == "--only") {
      options.only.emplace_back(value());
    } else if (arg == "--warmup") {
      auto n = parse_count(arg, value());
      if (!n.ok()) return n.error();
      options.measure.warmup_frames = *n;
    } else if (arg == "--max-frames") {
      auto n = parse_count(arg, value());
      if (!n.ok()) return n.error();
      options.measure.max_frames = *n;
    } else {
      return usage_error(std::string(arg) + ": unknown argument");
    }
  }
  return options;
}

}  // namespace uno::bench
