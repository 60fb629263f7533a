// uno_bench's command line.
#pragma once

#include <string>
#include <vector>

#include "measure.hpp"
#include "uno/result.hpp"

namespace uno::bench {

struct BenchOptions {
  MeasureOptions measure;
  std::string json_path;             // --json FILE
  std::string csv_path;              // --csv FILE
  std::vector<std::string> only;     // --only NAME (repeatable): sequences whose name contains NAME
  bool baseline = true;              // --no-baseline: uno only
  bool help = false;
};

constexpr const char* kUsage =
    "usage: uno_bench [--json FILE] [--csv FILE] [--warmup N] [--max-frames N] [--only NAME]... [--no-baseline]\n"
    "  Replays every sequence under $UNO_DATA_DIR (default ../shared/data beside the source tree) and\n"
    "  synthetic:car/drone/handheld through uno::Odometry (and the OpenCV baseline when built), each in\n"
    "  its own forked child, and prints one Markdown table on stdout; progress goes to stderr.\n"
    "  --warmup N      heap allocations are counted from frame N on (default 10)\n"
    "  --max-frames N  replay at most N frames per sequence (default: all)\n"
    "  --only NAME     only sequences whose name contains NAME (repeatable)\n";

Result<BenchOptions> parse_bench_options(int argc, char** argv);

}  // namespace uno::bench
