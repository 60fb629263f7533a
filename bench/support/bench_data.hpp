// Where benchmarks find the shared sequences: $UNO_DATA_DIR, else
// ../shared/data next to the project (UNO_BENCH_DEFAULT_DATA_DIR).
#pragma once

#include <cstdlib>
#include <filesystem>

namespace uno::bench {

inline std::filesystem::path data_dir() {
  if (const char* env = std::getenv("UNO_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return UNO_BENCH_DEFAULT_DATA_DIR;
}

}  // namespace uno::bench
