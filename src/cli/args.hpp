// A minimal, strict command-line parser for the uno subcommands: options
// are declared up front, unknown options and missing values are usage
// errors that name the offending argument.
#pragma once

#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "uno/result.hpp"

namespace uno::cli {

struct OptionSpec {
  std::string name;  // "--out"
  bool takes_value;
};

struct ParsedArgs {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;  // flags map to ""

  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::optional<std::string> get(const std::string& name) const {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
  }
};

Result<ParsedArgs> parse_args(int argc, const char* const* argv, int first, const std::vector<OptionSpec>& specs);

// A usage error when `option` names something other than a regular file
// (a directory, /dev/null, a FIFO, nothing), saying which; ok when the
// option is absent. For the files read whole at start (--calib, --config).
Status check_file_option(const ParsedArgs& parsed, const std::string& option);

// For parse_integer: no upper bound beyond the parser's own (64 bits).
inline constexpr long long kNoUpperBound = std::numeric_limits<long long>::max();

// Parses an integer option value in [min_value, max_value]. Every integer
// option goes through here with its own range, so a value too large for
// the type it ends in (--threads 4294967298) is refused naming the option
// and the range, never wrapped; so is one beyond 64 bits.
Result<long long> parse_integer(const std::string& option, const std::string& text, long long min_value,
                                long long max_value);

// Parses a finite, positive decimal option value; the error names the option.
Result<double> parse_positive(const std::string& option, const std::string& text);

}  // namespace uno::cli
