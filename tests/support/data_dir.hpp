// Where the shared sequences are: $UNO_DATA_DIR, else ../shared/data beside
// the project (UNO_DEFAULT_DATA_DIR, set by CMake). One lookup for every
// program that reads the shared data, so that tests and benchmarks can never
// disagree on it. Depends on nothing but the standard library (no GoogleTest,
// no Google Benchmark).
#pragma once

#include <cstdlib>
#include <filesystem>

namespace uno::support {

inline std::filesystem::path data_dir() {
  if (const char* env = std::getenv("UNO_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return UNO_DEFAULT_DATA_DIR;
}

}  // namespace uno::support
