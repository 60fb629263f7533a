// Runs one measurement in a forked child, so that every row of the table has
// its own peak resident set (wait4()'s ru_maxrss) and a crash or a leak in
// one run cannot touch the next.
#pragma once

#include <functional>

#include "run_metrics.hpp"

namespace uno::bench {

// body runs in the child; its RunMetrics come back through a pipe. The
// parent adds peak_rss_mb and pipeline_rss_mb. A child that dies gives
// ok = false and says how it died.
RunMetrics run_forked(const std::function<RunMetrics()>& body);

// Resident set size of this process now, MB (from /proc/self/statm).
double current_rss_mb();
// Restarts the kernel's peak-RSS mark at the current RSS (Linux >= 4.0,
// /proc/self/clear_refs "5"), so that ru_maxrss covers only what follows:
// the frames, not the decoding before them. False if the kernel refused.
bool reset_peak_rss();

}  // namespace uno::bench
