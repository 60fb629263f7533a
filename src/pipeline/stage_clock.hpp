// The clock the pipeline measures latency with. It feeds statistics only:
// no decision in replay depends on it (that is what keeps replay
// deterministic); live capture's drops depend on timing by nature.
#pragma once

#include <chrono>
#include <cstdint>

namespace uno::pipeline {

inline std::int64_t stage_now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

}  // namespace uno::pipeline
