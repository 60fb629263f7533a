// The dataset indexes: the shared layout's times.txt and groundtruth.txt,
// TUM's rgb.txt and groundtruth.txt, EuRoC's cam0/data.csv, sensor.yaml and
// ground-truth data.csv, KITTI's times.txt and poses.txt. One folder per
// layout is written once with three 8x6 frames and valid files; the first
// input byte chooses the file the rest of the input replaces (restored
// afterwards), then the folder is opened and every frame it lists is read.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>

#include "fuzz_support.hpp"
#include "uno/image.hpp"
#include "uno/tools/dataset.hpp"
#include "uno/tools/image_io.hpp"

namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 8;
constexpr int kHeight = 6;
constexpr int kFrames = 3;
// More than any valid index here lists; a fuzzed one may list more frames
// (of the same images) and is read that far.
constexpr int kMaxFramesRead = 64;

constexpr const char* kCalibTxt = "100 101 3.5 2.5\n8 6\n";
constexpr const char* kTumGroundtruth = "# timestamp tx ty tz qx qy qz qw\n1.0 1 2 3 0 0 0 1\n1.1 1 2 3.5 0 0 0 1\n";
constexpr const char* kEurocSensorYaml =
    "sensor_type: camera\nT_BS:\n  cols: 4\n  rows: 4\n"
    "  data: [0.0, -1.0, 0.0, 0.1, 1.0, 0.0, 0.0, 0.2, 0.0, 0.0, 1.0, 0.3, 0.0, 0.0, 0.0, 1.0]\n"
    "rate_hz: 20\nresolution: [8, 6]\ncamera_model: pinhole\nintrinsics: [4.5, 4.6, 3.6, 2.4]\n"
    "distortion_model: radial-tangential\ndistortion_coefficients: [-0.28, 0.07, 0.0002, 1.7e-05]\n";
constexpr const char* kEurocGroundtruth =
    "#timestamp, p_x, p_y, p_z, q_w, q_x, q_y, q_z, v_x, v_y, v_z, bw_x, bw_y, bw_z, ba_x, ba_y, ba_z\n"
    "1000000000,1.0,2.0,3.0,1.0,0.0,0.0,0.0,0.1,0.2,0.3,0,0,0,0,0,0\n"
    "1050000000,0.0,0.0,0.0,0.7071067811865476,0.7071067811865476,0.0,0.0,0,0,0,0,0,0,0,0,0\n";
constexpr const char* kKittiCalib = "P0: 7.0 0 3.5 0 0 7.1 2.5 0 0 0 1 0\nP1: 7.0 0 3.5 -3.8 0 7.1 2.5 0 0 0 1 0\n";
constexpr const char* kKittiPoses =
    "1 0 0 0 0 1 0 0 0 0 1 0\n1 0 0 0.1 0 1 0 0 0 0 1 0.9\n1 0 0 0.2 0 1 0 0 0 0 1 1.8\n";

struct IndexFile {
  const char* layout_dir;
  const char* file;  // relative to the layout's folder
  const char* valid;
};

constexpr IndexFile kIndexFiles[] = {
    {"shared", "times.txt", "0.0\n0.05\n0.1\n"},
    {"shared", "groundtruth.txt", kTumGroundtruth},
    {"tum", "rgb.txt", "# timestamp filename\n1.0 rgb/1.0.png\n1.05 rgb/1.05.png\n1.1 rgb/1.1.png\n"},
    {"tum", "groundtruth.txt", kTumGroundtruth},
    {"euroc", "mav0/cam0/data.csv",
     "#timestamp [ns],filename\n1000000000,1000000000.png\n1050000000,1050000000.png\n1100000000,1100000000.png\n"},
    {"euroc", "mav0/cam0/sensor.yaml", kEurocSensorYaml},
    {"euroc", "mav0/state_groundtruth_estimate0/data.csv", kEurocGroundtruth},
    {"kitti", "times.txt", "0.000000e+00\n1.036986e-01\n2.073972e-01\n"},
    {"kitti", "poses.txt", kKittiPoses},
};

void write_text(const fs::path& path, const std::string& text) {
  fs::create_directories(path.parent_path());
  uno::fuzz::write_file(path, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
}

void write_frame(const fs::path& path, int frame) {
  fs::create_directories(path.parent_path());
  uno::Image image(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) image.at(x, y) = static_cast<std::uint8_t>(31 * x + 17 * y + 50 * frame);
  }
  if (!uno::write_gray_png(path.string(), image.view())) std::abort();
}

void write_layouts(const fs::path& root) {
  const char* tum_names[kFrames] = {"1.0", "1.05", "1.1"};
  const char* euroc_names[kFrames] = {"1000000000", "1050000000", "1100000000"};
  for (int i = 0; i < kFrames; ++i) {
    write_frame(root / "shared" / "images" / ("00000" + std::to_string(i) + ".png"), i);
    write_frame(root / "tum" / "rgb" / (std::string(tum_names[i]) + ".png"), i);
    write_frame(root / "euroc" / "mav0" / "cam0" / "data" / (std::string(euroc_names[i]) + ".png"), i);
    write_frame(root / "kitti" / "image_0" / ("00000" + std::to_string(i) + ".png"), i);
  }
  write_text(root / "shared" / "calib.txt", kCalibTxt);
  write_text(root / "tum_calib.txt", kCalibTxt);
  write_text(root / "kitti" / "calib.txt", kKittiCalib);
  for (const IndexFile& f : kIndexFiles) write_text(root / f.layout_dir / f.file, f.valid);
}

void read_frames(uno::FrameSource& source) {
  for (int i = 0; i < kMaxFramesRead; ++i) {
    auto frame = source.next();
    if (!frame || !frame->has_value()) return;
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const fs::path root = [] {
    const fs::path r = uno::fuzz::scratch_dir() / "datasets";
    write_layouts(r);
    return r;
  }();
  if (size == 0) return 0;
  const IndexFile& target = kIndexFiles[data[0] % std::size(kIndexFiles)];
  const fs::path file = root / target.layout_dir / target.file;
  uno::fuzz::write_file(file, data + 1, size - 1);

  uno::DatasetOptions options;
  if (std::string(target.layout_dir) == "tum") options.calib_path = (root / "tum_calib.txt").string();
  auto dataset = uno::open_dataset((root / target.layout_dir).string(), options);
  if (dataset && dataset->source) read_frames(*dataset->source);

  write_text(file, target.valid);
  return 0;
}
