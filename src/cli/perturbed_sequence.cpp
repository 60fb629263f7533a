#include "cli/perturbed_sequence.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <system_error>
#include <vector>

#include "uno/tools/image_io.hpp"
#include "uno/tools/synthetic.hpp"

namespace fs = std::filesystem;

namespace uno::perturb {
namespace {

std::vector<std::string> data_lines(const fs::path& path) {
  std::vector<std::string> lines;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

std::vector<fs::path> sorted_images(const fs::path& dir) {
  std::vector<fs::path> images;
  for (const auto& e : fs::directory_iterator(dir / "images")) images.push_back(e.path());
  std::sort(images.begin(), images.end());
  return images;
}

Status check_layout(const fs::path& in) {
  for (const char* part : {"calib.txt", "times.txt", "images"}) {
    if (!fs::exists(in / part)) {
      return input_error(in.string() + ": no " + part + " (a folder in the shared layout or synthetic:PROFILE)");
    }
  }
  return ok_status();
}

Status prepare_out(const fs::path& in, const fs::path& out, bool replace) {
  std::error_code ec;
  if (fs::exists(out, ec)) {
    if (!replace) return usage_error(out.string() + " exists; choose a new folder (or remove it)");
    fs::remove_all(out, ec);
  }
  fs::create_directories(out / "images", ec);
  if (ec) return input_error(out.string() + ": " + ec.message());
  fs::copy_file(in / "calib.txt", out / "calib.txt", ec);
  if (!ec && fs::exists(in / "groundtruth.txt")) fs::copy_file(in / "groundtruth.txt", out / "groundtruth.txt", ec);
  if (ec) return input_error(out.string() + ": " + ec.message());
  return ok_status();
}

}  // namespace

Result<std::string> resolve_source(const std::string& source, const std::string& render_dir) {
  const std::string prefix = "synthetic:";
  if (source.rfind(prefix, 0) != 0) return source;
  auto profile = parse_motion_profile(source.substr(prefix.size()));
  if (!profile.ok()) return profile.error();
  SyntheticConfig config;
  config.profile = *profile;
  UNO_TRY(write_synthetic_dataset(config, render_dir));
  return render_dir;
}

Result<int> write_perturbed_sequence(const std::string& in_dir, const std::string& out_dir, int step, bool replace,
                                     const FramePerturbation& perturbation) {
  const fs::path in = in_dir, out = out_dir;
  UNO_TRY(check_layout(in));
  const auto images = sorted_images(in);
  const auto times = data_lines(in / "times.txt");
  if (images.size() != times.size()) return input_error(in_dir + ": images and times.txt differ in count");
  UNO_TRY(prepare_out(in, out, replace));
  std::ofstream times_out(out / "times.txt");
  std::ofstream log(out / "perturbations.txt");
  const auto stride = static_cast<std::size_t>(step);
  const int kept = static_cast<int>((images.size() + stride - 1) / stride);
  Image image;
  for (int k = 0; k < kept; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) * stride;
    UNO_TRY(read_gray_image(images[i].string(), &image));
    const std::string what = perturbation(k, kept, image);
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", k);
    UNO_TRY(write_gray_png((out / "images" / name).string(), image.view()));
    times_out << times[i] << "\n";
    log << k << " " << i << " " << what << "\n";
  }
  if (!times_out || !log) return input_error(out_dir + ": write failed");
  return kept;
}

}  // namespace uno::perturb
