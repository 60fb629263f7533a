// uno-hard-set: one sequence of the hard evaluation set (issue 25, item 5),
// written to a scratch folder in the shared layout: every N-th frame only,
// with the degradations of degrade.hpp. The calibration and ground truth
// are copied unchanged (the evaluation pairs estimates with ground truth by
// time, so the extra rows do no harm); nothing is committed, run.sh
// regenerates the whole set.
//
//   uno-hard-set SOURCE OUT_DIR [--step N]
//   SOURCE: a folder in the shared layout (../shared/data/*) or synthetic:PROFILE
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "degrade.hpp"
#include "uno/tools/image_io.hpp"
#include "uno/tools/synthetic.hpp"

namespace fs = std::filesystem;

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "uno-hard-set: %s\n", message.c_str());
  return 3;
}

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

// synthetic:PROFILE is rendered (with the profile's defaults) beside OUT_DIR first.
std::string resolve_source(const std::string& source, const fs::path& out, std::string* error) {
  const std::string prefix = "synthetic:";
  if (source.rfind(prefix, 0) != 0) return source;
  auto profile = uno::parse_motion_profile(source.substr(prefix.size()));
  if (!profile.ok()) {
    *error = profile.error().message;
    return {};
  }
  uno::SyntheticConfig config;
  config.profile = *profile;
  const std::string raw = out.string() + ".raw";
  if (auto s = uno::write_synthetic_dataset(config, raw); !s.ok()) *error = s.error().message;
  return raw;
}

int write_set(const fs::path& in, const fs::path& out, int step) {
  const auto images = sorted_images(in);
  const auto times = data_lines(in / "times.txt");
  if (images.size() != times.size()) return fail(in.string() + ": images and times.txt differ in count");
  fs::create_directories(out / "images");
  fs::copy_file(in / "calib.txt", out / "calib.txt", fs::copy_options::overwrite_existing);
  if (fs::exists(in / "groundtruth.txt")) {
    fs::copy_file(in / "groundtruth.txt", out / "groundtruth.txt", fs::copy_options::overwrite_existing);
  }
  std::ofstream times_out(out / "times.txt");
  std::ofstream log(out / "degradations.txt");
  const int kept = static_cast<int>((images.size() + static_cast<std::size_t>(step) - 1) /
                                    static_cast<std::size_t>(step));
  uno::Image image;
  for (int k = 0; k < kept; ++k) {
    const std::size_t i = static_cast<std::size_t>(k) * static_cast<std::size_t>(step);
    if (auto s = uno::read_gray_image(images[i].string(), &image); !s.ok()) return fail(s.error().message);
    const auto d = uno::hard_set::degradation_of(k, kept);
    uno::hard_set::apply(d, image);
    char name[32];
    std::snprintf(name, sizeof(name), "%06d.png", k);
    if (auto s = uno::write_gray_png((out / "images" / name).string(), image.view()); !s.ok()) {
      return fail(s.error().message);
    }
    times_out << times[i] << "\n";
    log << k << " " << i << " " << uno::hard_set::to_string(d) << "\n";
  }
  std::printf("%s: %d of %zu frames (every %d-th)\n", out.string().c_str(), kept, images.size(), step);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const bool help = argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h");
  if (help || (argc != 3 && !(argc == 5 && std::string(argv[3]) == "--step"))) {
    std::fprintf(help ? stdout : stderr,
                 "usage: uno-hard-set SOURCE OUT_DIR [--step N]\n"
                 "  writes SOURCE's every N-th frame (default 2) with blur, exposure jumps, black frames and a\n"
                 "  low-texture stretch into OUT_DIR (bench/experiments/2026-12-24-hard-set-baseline.md)\n");
    return help ? 0 : 2;
  }
  const int step = argc == 5 ? std::atoi(argv[4]) : 2;
  if (step < 1) return fail("--step must be >= 1");
  const fs::path out = argv[2];
  std::string error;
  const std::string in = resolve_source(argv[1], out, &error);
  if (!error.empty()) return fail(error);
  fs::remove_all(out);
  return write_set(in, out, step);
}
