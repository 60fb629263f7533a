// The report as a Markdown table (stdout, pasted as is into the README),
// JSON and CSV (every measured field, for scripts).
#pragma once

#include <cstdio>
#include <string>

#include "bench_row.hpp"
#include "uno/result.hpp"

namespace uno::bench {

void print_markdown_table(const BenchReport& report, std::FILE* out);
Status write_json(const BenchReport& report, const std::string& path);
Status write_csv(const BenchReport& report, const std::string& path);

}  // namespace uno::bench
