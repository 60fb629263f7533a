// `uno run [SOURCE] [options]`: runs odometry on a source and writes the
// trajectory. See README "CLI" for the contract.
#pragma once

#include <cstdio>

namespace uno::cli {

int run_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err);

}  // namespace uno::cli
