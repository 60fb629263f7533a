// `uno cameras`: lists the attached cameras with their pixel formats and
// sizes (V4L2, then libcamera, where built). Exit 0 when none are found.
#pragma once

#include <cstdio>

namespace uno::cli {

int cameras_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err);

}  // namespace uno::cli
