// One row of the table: a sequence, uno's run and the baseline's run.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "run_metrics.hpp"

namespace uno::bench {

struct BenchRow {
  std::string sequence;
  RunMetrics uno;
  std::optional<RunMetrics> baseline;  // absent when the baseline was not built or not asked for
};

struct BenchReport {
  std::vector<BenchRow> rows;
  std::size_t warmup_frames = 0;
  std::string baseline_note;  // why the baseline columns are empty, when they are
};

}  // namespace uno::bench
