// Where the shared sequences are: $UNO_DATA_DIR, else ../shared/data beside
// the project (UNO_DEFAULT_DATA_DIR, set by CMake). One lookup for every
// program that reads the shared data, so that tests and benchmarks can never
// disagree on it. Depends on nothing but the standard library (no GoogleTest,
// no Google Benchmark).
//
// Defined in data_dir.cpp, the one file CMake gives the folder's absolute
// path: in an inline function here it would be compiled into every object
// that includes this header, and a clone in another folder would then miss
// the compiler cache for each of them (.ci/test keys the cache so that it
// hits).
#pragma once

#include <filesystem>

namespace uno::support {

std::filesystem::path data_dir();

}  // namespace uno::support
