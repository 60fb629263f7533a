// The preamble of every kernel body in reference/: the set's namespace is
// `reference` unless an instruction-set twin (avx2/, neon/) named another
// before including the body. A body includes nothing else (see
// frontend_kernels.hpp) but fragments that include nothing themselves
// (kernels/bilinear_inside.inc).
#pragma once

#include "frontend/kernels/frontend_kernels.hpp"

#ifndef UNO_KERNEL_SET
#define UNO_KERNEL_SET reference
#endif
