// write_synthetic_dataset: a synthetic sequence as a folder in the shared
// layout, so that every dataset tool (and other programs) can read it.
#include <cinttypes>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "synthetic/depth_png.hpp"
#include "uno/tools/image_io.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

constexpr std::size_t kPathChars = 32;

std::string frame_file(const std::filesystem::path& folder, std::uint64_t index) {
  char name[kPathChars];
  std::snprintf(name, sizeof name, "%06" PRIu64 ".png", index);
  return (folder / name).string();
}

// Exact decimal seconds from integer nanoseconds (no float rounding).
void print_seconds(std::FILE* f, TimeNs t_ns) {
  std::fprintf(f, "%" PRId64 ".%09" PRId64, t_ns / kNsPerSecond, t_ns % kNsPerSecond);
}

class TextFile {
 public:
  explicit TextFile(const std::filesystem::path& path) : path_(path.string()), f_(std::fopen(path_.c_str(), "w")) {}
  ~TextFile() {
    if (f_ != nullptr) std::fclose(f_);
  }
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;

  std::FILE* get() const { return f_; }
  Status close() {
    if (f_ == nullptr) return runtime_error(path_ + ": cannot open for writing");
    const bool failed = std::ferror(f_) != 0;
    const bool closed = std::fclose(f_) == 0;
    f_ = nullptr;
    if (failed || !closed) return runtime_error(path_ + ": write failed (disk full?)");
    return ok_status();
  }

 private:
  std::string path_;
  std::FILE* f_;
};

Status write_calibration(const SyntheticSequence& seq, const std::filesystem::path& dir) {
  TextFile f(dir / "calib.txt");
  if (f.get() != nullptr) {
    const CameraIntrinsics& k = seq.camera().intrinsics();
    std::fprintf(f.get(), "# %s: ideal pinhole, no distortion\n", seq.describe().c_str());
    std::fprintf(f.get(), "%.9g %.9g %.9g %.9g 0 0 0 0\n%d %d\n", k.fx, k.fy, k.cx, k.cy, k.width, k.height);
  }
  return f.close();
}

Status write_times_and_groundtruth(const SyntheticSequence& seq, const std::filesystem::path& dir) {
  TextFile times(dir / "times.txt");
  TextFile gt(dir / "groundtruth.txt");
  if (times.get() != nullptr && gt.get() != nullptr) {
    std::fprintf(gt.get(), "# %s: t tx ty tz qx qy qz qw, camera-to-world (x right, y down, z forward)\n",
                 seq.describe().c_str());
    for (const StampedPose& p : seq.groundtruth()) {
      print_seconds(times.get(), p.t_ns);
      std::fputc('\n', times.get());
      Quat q = p.T_world_cam.quaternion();
      if (q.w() < 0.0) q.coeffs() = -q.coeffs();  // one sign per rotation: qw >= 0
      const Vec3& t = p.T_world_cam.translation();
      print_seconds(gt.get(), p.t_ns);
      std::fprintf(gt.get(), " %.9f %.9f %.9f %.9f %.9f %.9f %.9f\n", t.x(), t.y(), t.z(), q.x(), q.y(), q.z(), q.w());
    }
  }
  UNO_TRY(times.close());
  return gt.close();
}

Status make_folder(const std::filesystem::path& path) {
  std::error_code ec;
  std::filesystem::create_directories(path, ec);
  if (ec) return runtime_error(path.string() + ": cannot create folder: " + ec.message());
  return ok_status();
}

}  // namespace

Status write_synthetic_dataset(const SyntheticConfig& config, const std::string& dir) {
  auto created = SyntheticSequence::create(config);
  if (!created.ok()) return created.error();
  SyntheticSequence& seq = **created;
  const std::filesystem::path root(dir);
  UNO_TRY(make_folder(root / "images"));
  if (config.render_depth) UNO_TRY(make_folder(root / "depth"));
  UNO_TRY(write_calibration(seq, root));
  UNO_TRY(write_times_and_groundtruth(seq, root));
  for (;;) {
    auto next = seq.next();
    if (!next.ok()) return next.error();
    if (!next->has_value()) break;
    const Frame& frame = **next;
    UNO_TRY(write_gray_png(frame_file(root / "images", frame.index), frame.image));
    if (config.render_depth) {
      UNO_TRY(synthetic::write_depth_png_mm(frame_file(root / "depth", frame.index), seq.depth_m(),
                                            frame.image.width, frame.image.height));
    }
  }
  return ok_status();
}

}  // namespace uno
