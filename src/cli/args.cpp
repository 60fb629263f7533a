#include "cli/args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "io/c_file.hpp"

namespace uno::cli {

Result<ParsedArgs> parse_args(int argc, const char* const* argv, int first, const std::vector<OptionSpec>& specs) {
  ParsedArgs parsed;
  for (int i = first; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.size() < 2 || arg.rfind("--", 0) != 0) {
      parsed.positional.push_back(arg);
      continue;
    }
    const OptionSpec* spec = nullptr;
    for (const auto& s : specs) {
      if (s.name == arg) spec = &s;
    }
    if (spec == nullptr) return usage_error("unknown option '" + arg + "'");
    if (!spec->takes_value) {
      parsed.values[arg] = "";
      continue;
    }
    if (i + 1 >= argc) return usage_error("option '" + arg + "' needs a value");
    parsed.values[arg] = argv[++i];
  }
  return parsed;
}

Status check_file_option(const ParsedArgs& parsed, const std::string& option) {
  const auto path = parsed.get(option);
  if (!path) return ok_status();
  if (const std::string why = io::regular_file_problem(*path); !why.empty()) {
    return usage_error("option '" + option + "': " + *path + ": " + why);
  }
  return ok_status();
}

Result<long long> parse_integer(const std::string& option, const std::string& text, long long min_value,
                                long long max_value) {
  const std::string range = max_value == kNoUpperBound
                                ? "an integer >= " + std::to_string(min_value)
                                : "an integer in " + std::to_string(min_value) + ".." + std::to_string(max_value);
  errno = 0;
  char* end = nullptr;
  const long long value = std::strtoll(text.c_str(), &end, 10);
  if (text.empty() || end == nullptr || *end != '\0' || end == text.c_str()) {
    return usage_error("option '" + option + "' expects " + range + ", got '" + text + "'");
  }
  if (errno == ERANGE || value < min_value || value > max_value) {
    return usage_error("option '" + option + "' must be " + range + ", got '" + text + "' (out of range)");
  }
  return value;
}

Result<double> parse_positive(const std::string& option, const std::string& text) {
  errno = 0;
  char* end = nullptr;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end == nullptr || *end != '\0' || errno != 0 || !std::isfinite(value) || !(value > 0.0)) {
    return usage_error("option '" + option + "' expects a positive number, got '" + text + "'");
  }
  return value;
}

}  // namespace uno::cli
