// A minimal, strict command-line parser for the uno subcommands: options
// are declared up front, unknown options and missing values are usage
// errors that name the offending argument.
#pragma once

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

// Parses a non-negative integer option value; the error names the option.
Result<long long> parse_count(const std::string& option, const std::string& text);

// Parses a finite, positive decimal option value; the error names the option.
Result<double> parse_positive(const std::string& option, const std::string& text);

}  // namespace uno::cli
