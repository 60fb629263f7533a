// The camera SOURCEs of `uno run` / `uno record`: /dev/videoN through the
// V4L2 adapter (platform/v4l2), libcamera:INDEX or libcamera:ID through the
// libcamera adapter (platform/libcamera), where the build has them. Without --calib the
// camera runs on a documented pinhole guess, with a warning
// (platform/v4l2/README.md).
#pragma once

#include <string>
#include <vector>

#include "cli/args.hpp"
#include "cli/source_factory.hpp"

namespace uno::cli {

// /dev/videoN, any character device (e.g. /dev/v4l/by-id/... links), or
// libcamera:... (recognised even in a build without libcamera, which then
// says so instead of looking for a file of that name).
bool is_camera_spec(const std::string& spec);
Result<OpenedSource> open_camera(const std::string& spec, const SourceOptions& options);

// specs plus --pixel-format, --size and --fps, the camera options run and
// record share; read_camera_options puts them into options.camera.
std::vector<OptionSpec> with_camera_options(std::vector<OptionSpec> specs);
void read_camera_options(const ParsedArgs& parsed, SourceOptions& options);

}  // namespace uno::cli
