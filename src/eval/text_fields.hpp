// Splitting the lines of trajectory text files into number fields.
#pragma once

#include <optional>
#include <string_view>

namespace uno::eval {

// Blank lines and lines whose first non-blank character is '#' carry no data.
bool is_data_line(std::string_view line);

// Splits on blanks, tabs and commas (EuRoC-style CSV exports) into out[0..capacity).
// Returns the true field count, which may exceed capacity: callers report it.
int split_fields(std::string_view line, std::string_view* out, int capacity);

// A whole field as a double (locale-independent, an optional leading '+').
// nullopt if any character is left over.
std::optional<double> parse_double_field(std::string_view field);

}  // namespace uno::eval
