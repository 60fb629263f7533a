// Counts C++ heap allocations made by the test binary (the global operator
// new is replaced in allocation_counter.cpp), to check no-allocation paths.
#pragma once

#include <cstddef>

namespace uno::test {

std::size_t allocation_count();

}  // namespace uno::test
