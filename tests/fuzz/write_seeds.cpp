// Writes the binary seeds of tests/fuzz/corpus (`fuzz_write_seeds DIR`):
// replay logs, model files, images and camera buffers, small and valid, so
// that the fuzzers start from inputs the parsers accept. The text seeds
// (calibrations, configurations, indexes, trajectories) are written by hand.
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "io/fixture_writers.hpp"
#include "io/unolog_writer.hpp"
#include "support/constructed_model.hpp"
#include "uno/image.hpp"
#include "uno/tools/image_io.hpp"

namespace fs = std::filesystem;

namespace {

std::vector<std::uint8_t> read_all(const fs::path& path) { return uno::test::read_bytes(path); }

void write_seed(const fs::path& path, std::uint8_t prefix_byte, const std::vector<std::uint8_t>& bytes,
                bool prefixed = true) {
  std::vector<std::uint8_t> out;
  if (prefixed) out.push_back(prefix_byte);
  out.insert(out.end(), bytes.begin(), bytes.end());
  fs::create_directories(path.parent_path());
  uno::test::write_bytes(path, out);
}

std::vector<std::uint8_t> pattern(int width, int height, int channels) {
  std::vector<std::uint8_t> p(static_cast<std::size_t>(width * height * channels));
  for (std::size_t i = 0; i < p.size(); ++i) p[i] = static_cast<std::uint8_t>(i * 37 + (i >> 3));
  return p;
}

uno::Camera small_camera(int width, int height) {
  uno::CameraIntrinsics k;
  k.type = uno::CameraModelType::kRadTan;
  k.width = width;
  k.height = height;
  k.fx = 10.0;
  k.fy = 10.5;
  k.cx = width / 2.0;
  k.cy = height / 2.0;
  k.dist = {-0.1, 0.01, 0.001, -0.001, 0.0};
  return *uno::Camera::create(k);
}

void write_logs(const fs::path& dir, const fs::path& tmp) {
  for (const bool close : {true, false}) {
    const fs::path log = tmp / "seed.unolog";
    auto writer = uno::io::UnologWriter::create(log.string(), small_camera(8, 6), "seed");
    if (!writer) return;
    for (int i = 0; i < 3; ++i) {
      uno::Image image(8, 6);
      for (int y = 0; y < 6; ++y)
        for (int x = 0; x < 8; ++x) image.at(x, y) = static_cast<std::uint8_t>(x * 30 + y * 7 + i);
      (void)(*writer)->write(uno::Frame{static_cast<std::uint64_t>(10 + i), 1000000 * (i + 1), image.view()});
    }
    if (close) (void)(*writer)->close();
    writer->reset();
    // 3: reseal the header's and the records' CRCs (fuzz_unolog.cpp).
    write_seed(dir / "unolog" / (close ? "closed_3_frames" : "unclosed_3_frames"), 3, read_all(log));
  }
}

void write_images(const fs::path& dir, const fs::path& tmp) {
  using uno::test::PngFixture;
  const fs::path image_dir = dir / "image";
  fs::create_directories(image_dir);
  uno::test::write_png_fixture(image_dir / "grey8.png", {8, 6, 0, 8, false, pattern(8, 6, 1), {}});
  uno::test::write_png_fixture(image_dir / "rgb8.png", {8, 6, 2, 8, false, pattern(8, 6, 3), {}});
  uno::test::write_png_fixture(image_dir / "grey16.png", {8, 6, 0, 16, false, pattern(8, 6, 2), {}});
  uno::test::write_png_fixture(image_dir / "rgba16_interlaced.png", {4, 3, 6, 16, true, pattern(4, 3, 8), {}});
  uno::test::write_png_fixture(image_dir / "palette.png",
                               {4, 3, 3, 8, false, std::vector<std::uint8_t>(12, 1), {0, 0, 0, 255, 255, 255}});
  uno::test::write_jpeg_fixture(image_dir / "grey.jpg", 16, 8, 1, pattern(16, 8, 1), 80);
  uno::test::write_jpeg_fixture(image_dir / "rgb.jpg", 16, 8, 3, pattern(16, 8, 3), 80);

  // Camera buffers: format, width (u16), height (u16), bytes per line (u16), pixels.
  const auto buffer = [](std::uint8_t format, int w, int h, int bpl, std::vector<std::uint8_t> pixels) {
    std::vector<std::uint8_t> out = {format,
                                     static_cast<std::uint8_t>(w),
                                     static_cast<std::uint8_t>(w >> 8),
                                     static_cast<std::uint8_t>(h),
                                     static_cast<std::uint8_t>(h >> 8),
                                     static_cast<std::uint8_t>(bpl),
                                     static_cast<std::uint8_t>(bpl >> 8)};
    out.insert(out.end(), pixels.begin(), pixels.end());
    return out;
  };
  const fs::path grey_dir = dir / "grey_conversion";
  const char* names[] = {"grey", "yuyv", "uyvy", "rgb", "bgr", "nv12"};
  const int bytes_per_pixel[] = {1, 2, 2, 3, 3, 1};
  for (std::uint8_t f = 0; f < 6; ++f) {
    const int bpl = 8 * bytes_per_pixel[f] + 4;  // padded lines
    const int rows = f == 5 ? 9 : 6;             // NV12: the UV plane after the Y plane
    write_seed(grey_dir / names[f], 0, buffer(f, 8, 6, bpl, pattern(bpl, rows, 1)), false);
  }
  write_seed(grey_dir / "mjpeg", 0, buffer(6, 16, 8, 0, read_all(image_dir / "grey.jpg")), false);
  (void)tmp;
}

// Single networks, the smallest the specs allow: the whole model (tens of
// KB of weights) would make each input slow and leave the records' code
// no better covered. 0: read as a whole file (fuzz_model.cpp).
void write_models(const fs::path& dir) {
  using namespace uno::nn;
  const test::ConstantNetwork graph(networks::graph_scorer_spec(), test::kConstructedQuant);
  const std::pair<const char*, const test::ConstantNetwork*> seeds[] = {{"bundle_graph", &graph}};
  for (const auto& [name, network] : seeds) {
    const BundleNetwork n[] = {{&network->spec(), &network->values()}};
    std::vector<std::uint8_t> bytes;
    if (!write_model_bundle(1, n, bytes).ok()) {
      std::fprintf(stderr, "fuzz_write_seeds: %s does not build\n", name);
      continue;
    }
    write_seed(dir / "model" / name, 0, bytes);
    // The same network as a version-1 file (one unnamed graph), 1: the envelope rebuilt.
    Graph g;
    if (build_graph(network->spec(), network->values(), g).ok())
      write_seed(dir / "model" / ("v1_" + std::string(name)), 0, write_model(g));
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: fuzz_write_seeds CORPUS_DIR\n");
    return 2;
  }
  const fs::path dir = argv[1];
  const fs::path tmp = fs::temp_directory_path() / "uno-fuzz-seeds";
  fs::create_directories(tmp);
  write_logs(dir, tmp);
  write_images(dir, tmp);
  write_models(dir);
  fs::remove_all(tmp);
  return 0;
}
