// times.txt of the shared and KITTI layouts: one time in seconds per data
// line, in the order of the sorted image files.
#pragma once

#include <filesystem>
#include <string>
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

// The text of a dataset index (times.txt, rgb.txt, data.csv, ground truth),
// for io::data_lines(text, io::Comments::kWholeLine). A missing file is a
// kInput error naming it.
Result<std::string> read_index_text(const std::filesystem::path& path);

}  // namespace uno::dataset
