// `uno record [SOURCE] OUT.unolog [options]`: writes the frames of any
// source `uno run` accepts into a replay log. See README "CLI".
#pragma once

#include <cstdio>

namespace uno::cli {

int record_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err);

}  // namespace uno::cli
