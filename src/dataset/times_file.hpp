// times.txt of the shared and KITTI layouts: one time in seconds per data
// line, in the order of the sorted image files.
#pragma once

#include <filesystem>
#include <vector>

#include "uno/result.hpp"
#include "uno/time.hpp"

namespace uno::dataset {

// Errors name the file and line: a missing file, a malformed time, a time
// that does not come after the previous line's.
Result<std::vector<TimeNs>> read_times_file(const std::filesystem::path& path);

// The strictly-increasing rule shared by every timestamped list: equal or
// decreasing times would make frame association and the pipeline's clock
// ambiguous.
Status check_increasing(TimeNs previous_t_ns, TimeNs t_ns, const std::filesystem::path& path, int line_number);

}  // namespace uno::dataset
