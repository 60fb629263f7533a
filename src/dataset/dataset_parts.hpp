// The steps every layout reader shares: choosing the calibration, pairing
// times with images, reading TUM-format ground truth, and assembling the
// Dataset around an ImageListSource.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dataset/image_list_source.hpp"
#include "uno/camera/camera.hpp"
#include "uno/result.hpp"
#include "uno/tools/calibration_io.hpp"
#include "uno/tools/dataset.hpp"

namespace uno::dataset {

// The folder as given, made absolute and without a trailing separator, so
// that its name (TUM's freiburgN, KITTI's sequence number) can be read.
std::filesystem::path normalized_dir(const std::string& dir);

// A calibration file, checked to exist first so that the error is kInput
// naming it whatever the file's format.
Result<Camera> load_calibration_file(const std::filesystem::path& path, std::optional<ImageSize> size_hint);

// The header size of an image, for calibrations that carry none.
Result<ImageSize> image_size_of(const std::string& image_path);

// options.calib_path when set (checked against the first image's size, since
// a user-supplied file may lack one or belong to other images), else nullopt.
Result<std::optional<Camera>> calibration_override(const DatasetOptions& options, const std::string& first_image);

// The images of image_dir in file-name order, each paired with the line of
// times_path at its position (KITTI, the shared layout); differing counts
// are an error naming both.
Result<std::vector<ImageEntry>> read_timed_image_folder(const std::filesystem::path& image_dir,
                                                        const std::filesystem::path& times_path);

// A list file of "time filename" lines (EuRoC's data.csv, TUM's rgb.txt):
// times parsed by parse_time and strictly increasing, names resolved under
// image_dir; `expected` is the line format quoted in errors.
using TimeParser = Result<TimeNs> (*)(std::string_view text);
Result<std::vector<ImageEntry>> read_image_list(const std::filesystem::path& list_path,
                                                const std::filesystem::path& image_dir, TimeParser parse_time,
                                                const char* expected);

// groundtruth.txt (TUM format) when the file exists; absent is not an error.
Status attach_tum_groundtruth(const std::filesystem::path& path, Dataset* dataset);

// The Dataset of a layout, its source described as "<layout> layout: <dir>".
Result<Dataset> make_dataset(DatasetLayout layout, const std::filesystem::path& dir, const Camera& camera,
                             std::vector<ImageEntry> frames);

}  // namespace uno::dataset
