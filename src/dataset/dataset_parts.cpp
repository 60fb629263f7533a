#include "dataset/dataset_parts.hpp"

#include <array>
#include <string_view>
#include <utility>

#include "dataset/image_folder.hpp"
#include "dataset/times_file.hpp"
#include "io/text_lines.hpp"
#include "uno/tools/image_io.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace uno::dataset {

std::filesystem::path normalized_dir(const std::string& dir) {
  std::error_code ec;
  std::filesystem::path absolute = std::filesystem::absolute(dir, ec);
  if (ec) absolute = dir;
  absolute = absolute.lexically_normal();
  if (absolute.filename().empty() && absolute.has_parent_path()) absolute = absolute.parent_path();
  return absolute;
}

Result<Camera> load_calibration_file(const std::filesystem::path& path, std::optional<ImageSize> size_hint) {
  return load_calibration(path.string(), size_hint);
}

Result<ImageSize> image_size_of(const std::string& image_path) {
  ImageSize size;
  UNO_TRY(read_image_size(image_path, &size.width, &size.height));
  return size;
}

Result<std::optional<Camera>> calibration_override(const DatasetOptions& options, const std::string& first_image) {
  if (options.calib_path.empty()) return std::optional<Camera>{};
  auto size = image_size_of(first_image);
  if (!size) return size.error();
  auto camera = load_calibration_file(options.calib_path, *size);
  if (!camera) return camera.error();
  return std::optional<Camera>(*camera);
}

Result<std::vector<ImageEntry>> read_timed_image_folder(const std::filesystem::path& image_dir,
                                                        const std::filesystem::path& times_path) {
  auto images = list_image_files(image_dir);
  if (!images) return images.error();
  auto times = read_times_file(times_path);
  if (!times) return times.error();
  if (times->size() != images->size()) {
    return input_error(times_path.string() + " has " + std::to_string(times->size()) + " times but " +
                       image_dir.string() + " holds " + std::to_string(images->size()) +
                       " images (one time per image, in file-name order)");
  }
  std::vector<ImageEntry> frames(times->size());
  for (std::size_t i = 0; i < frames.size(); ++i) frames[i] = {(*times)[i], (*images)[i]};
  return frames;
}

Result<std::vector<ImageEntry>> read_image_list(const std::filesystem::path& list_path,
                                                const std::filesystem::path& image_dir, TimeParser parse_time,
                                                const char* expected) {
  auto text = read_index_text(list_path);
  if (!text) return text.error();
  const std::vector<io::TextLine> lines = io::data_lines(*text, io::Comments::kWholeLine);
  std::vector<ImageEntry> frames;
  frames.reserve(lines.size());
  std::array<std::string_view, 2> fields;
  for (const io::TextLine& line : lines) {
    const std::string where = io::location(list_path.string(), line.number);
    if (io::split_fields(line.text, fields) != 2) return input_error(where + "expected \"" + expected + "\"");
    auto t_ns = parse_time(fields[0]);
    if (!t_ns) return input_error(where + t_ns.error().message);
    if (!frames.empty()) UNO_TRY(check_increasing(frames.back().t_ns, *t_ns, list_path, line.number));
    frames.push_back({*t_ns, (image_dir / fields[1]).string()});
  }
  if (frames.empty()) return input_error(list_path.string() + " lists no images");
  return frames;
}

Status attach_tum_groundtruth(const std::filesystem::path& path, Dataset* dataset) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return ok_status();
  auto trajectory = read_trajectory(path.string(), TrajectoryFormat::kTum);
  if (!trajectory) return trajectory.error();
  dataset->groundtruth = std::move(*trajectory);
  dataset->groundtruth_path = path.string();
  return ok_status();
}

Result<Dataset> make_dataset(DatasetLayout layout, const std::filesystem::path& dir, const Camera& camera,
                             std::vector<ImageEntry> frames) {
  auto source =
      ImageListSource::create(camera, std::move(frames), std::string(to_string(layout)) + " layout: " + dir.string());
  if (!source) return source.error();
  Dataset dataset;
  dataset.layout = layout;
  dataset.source = std::move(*source);
  return dataset;
}

}  // namespace uno::dataset
