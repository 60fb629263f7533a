// TUM RGB-D: rgb.txt ("timestamp filename", '#' comments) naming images
// under rgb/, optional groundtruth.txt (TUM format). The folder carries no
// calibration: --calib, else the published one of the camera in its name.
#include "dataset/dataset_parts.hpp"
#include "dataset/decimal_time.hpp"
#include "dataset/layout_readers.hpp"
#include "dataset/tum_intrinsics.hpp"

namespace uno::dataset {
namespace {

Result<std::vector<ImageEntry>> read_rgb_list(const std::filesystem::path& dir) {
  return read_image_list(dir / "rgb.txt", dir, parse_seconds_ns, "timestamp filename");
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
