// The AVX2 twin of reference/kernel_table.cpp: the same source, compiled for AVX2
// (the headers first, as baseline code: see frontend_kernels.hpp).
#include "frontend/kernels/frontend_kernels.hpp"

#pragma GCC target("avx2")
#define UNO_KERNEL_SET avx2
#include "frontend/kernels/reference/kernel_table.cpp"
