// TUM RGB-D: rgb.txt ("timestamp filename", '#' comments) naming images
// under rgb/, optional groundtruth.txt (TUM format). The folder carries no
// calibration: --calib, else the published one of the camera in its name.
#include "dataset/dataset_parts.hpp"
#include "dataset/decimal_time.hpp"
#include "dataset/layout_readers.hpp"
#include "dataset/text_lines.hpp"
#include "dataset/times_file.hpp"
#include "dataset/tum_intrinsics.hpp"

namespace uno::dataset {
namespace {

Result<std::vector<ImageEntry>> read_rgb_list(const std::filesystem::path& dir) {
  const auto list_path = dir / "rgb.txt";
  auto lines = read_data_lines(list_path);
  if (!lines) return lines.error();
  std::vector<ImageEntry> frames;
  frames.reserve(lines->size());
  for (const TextLine& line : *lines) {
    const auto fields = split_fields(line.text);
    if (fields.size() != 2) return input_error(where(list_path, line.number) + ": expected \"timestamp filename\"");
    auto t_ns = parse_seconds_ns(fields[0]);
    if (!t_ns) return input_error(where(list_path, line.number) + ": " + t_ns.error().message);
    if (!frames.empty()) UNO_TRY(check_increasing(frames.back().t_ns, *t_ns, list_path, line.number));
    frames.push_back({*t_ns, (dir / fields[1]).string()});
  }
  if (frames.empty()) return input_error(list_path.string() + " lists no images");
  return frames;
}

Result<Camera> tum_camera(const std::filesystem::path& dir, const DatasetOptions& options,
                          const std::string& first_image) {
  auto camera_override = calibration_override(options, first_image);
  if (!camera_override) return camera_override.error();
  if (*camera_override) return **camera_override;
  const auto published = tum_intrinsics_for_folder(dir.filename().string());
  if (!published) {
    return usage_error("TUM folder " + dir.string() +
                       " has no calibration and its name says no freiburg1/2/3 camera: pass --calib FILE");
  }
  return Camera::create(*published);
}

}  // namespace

Result<Dataset> open_tum_layout(const std::filesystem::path& dir, const DatasetOptions& options) {
  auto frames = read_rgb_list(dir);
  if (!frames) return frames.error();
  auto camera = tum_camera(dir, options, frames->front().path);
  if (!camera) return camera.error();
  auto dataset = make_dataset(DatasetLayout::kTum, dir, *camera, std::move(*frames));
  if (!dataset) return dataset.error();
  UNO_TRY(attach_tum_groundtruth(dir / "groundtruth.txt", &*dataset));
  return dataset;
}

}  // namespace uno::dataset
