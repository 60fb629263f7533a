// The shared layout (../shared/data): images/ in file-name order, times.txt
// one line per image, calib.txt, optional groundtruth.txt (TUM format).
#include "dataset/dataset_parts.hpp"
#include "dataset/layout_readers.hpp"

namespace uno::dataset {

Result<Dataset> open_shared_layout(const std::filesystem::path& dir, const DatasetOptions& options) {
  const auto image_dir = dir / "images";
  const auto times_path = dir / "times.txt";
  auto frames = read_timed_image_folder(image_dir, times_path);
  if (!frames) return frames.error();

  auto camera_override = calibration_override(options, frames->front().path);
  if (!camera_override) return camera_override.error();
  // calib.txt carries its own size: no hint, so that a wrong-sized image is
  // reported as that frame's error rather than the calibration's.
  auto camera = *camera_override ? Result<Camera>(**camera_override) : load_calibration_file(dir / "calib.txt", {});
  if (!camera) return camera.error();

  auto dataset = make_dataset(DatasetLayout::kShared, dir, *camera, std::move(*frames));
  if (!dataset) return dataset.error();
  UNO_TRY(attach_tum_groundtruth(dir / "groundtruth.txt", &*dataset));
  return dataset;
}

}  // namespace uno::dataset
