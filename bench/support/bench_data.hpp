// Where benchmarks find the shared sequences: the same lookup as the tests
// (data_dir.hpp: $UNO_DATA_DIR, else ../shared/data next to the project).
#pragma once

#include "data_dir.hpp"

namespace uno::bench {

using support::data_dir;

}  // namespace uno::bench
