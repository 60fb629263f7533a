// `uno perturb SOURCE OUT [options]`: a perturbed copy of a sequence (blur,
// noise, exposure jumps, black and near-uniform frames, dropped frames)
// with its ground truth, to measure how the odometry copes (issue 30).
// SOURCE: a folder in the shared layout or synthetic:PROFILE; OUT: a new
// folder in the shared layout that `uno run OUT` reads.
#pragma once

#include <cstdio>

namespace uno::cli {

int perturb_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err);

}  // namespace uno::cli
