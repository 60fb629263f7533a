#include "io/depth_folder_prior.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string_view>

#include "io/c_file.hpp"
#include "io/little_endian.hpp"
#include "io/png_codec.hpp"

namespace uno::io {
namespace {

static_assert(std::numeric_limits<float>::is_iec559, "raw depth maps are IEEE-754 binary32");

constexpr std::uint16_t kPngNoDepth = 0;
constexpr std::uint16_t kPngSaturated = 65535;  // "beyond range": no usable depth either
constexpr std::array<std::string_view, 2> kRawExtensions = {".f32", ".raw"};

std::string lower_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return extension;
}

bool is_png(const std::string& path) { return lower_extension(path) == ".png"; }

bool is_depth_file(const std::filesystem::path& file) {
  const std::string extension = lower_extension(file);
  return extension == ".png" || std::find(kRawExtensions.begin(), kRawExtensions.end(), extension) != kRawExtensions.end();
}

Result<std::vector<std::string>> list_depth_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return input_error("depth prior: missing folder " + dir.string());
  std::vector<std::string> files;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && is_depth_file(it->path())) files.push_back(it->path().string());
  }
  if (ec) return input_error("depth prior: cannot list " + dir.string() + ": " + ec.message());
  if (files.empty()) return input_error("depth prior: no depth maps (*.png, *.f32, *.raw) in " + dir.string());
  // Full paths share the folder prefix, so this is file-name order.
  std::sort(files.begin(), files.end());
  return files;
}

std::size_t pixel_count(int width, int height) { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height); }

// Size of a raw map from its file length (it has no header).
Result<std::uint64_t> file_bytes(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return input_error(path + ": cannot read size (" + ec.message() + ")");
  return static_cast<std::uint64_t>(bytes);
}

}  // namespace

DepthFolderPrior::DepthFolderPrior(std::filesystem::path dir, std::vector<std::string> files, int width, int height,
                                   double png_scale)
    : dir_(std::move(dir)),
      files_(std::move(files)),
      width_(width),
      height_(height),
      png_scale_(png_scale),
      depth_(pixel_count(width, height), 0.0f) {
  file_is_png_.reserve(files_.size());
  for (const std::string& file : files_) file_is_png_.push_back(is_png(file) ? 1 : 0);
  const bool any_png = std::find(file_is_png_.begin(), file_is_png_.end(), 1) != file_is_png_.end();
  const bool any_raw = std::find(file_is_png_.begin(), file_is_png_.end(), 0) != file_is_png_.end();
  if (any_png) png_codes_.resize(pixel_count(width, height));
  if (any_raw) f32_bytes_.resize(4 * pixel_count(width, height));
}

Result<std::unique_ptr<DepthFolderPrior>> DepthFolderPrior::open(const std::filesystem::path& dir, int width, int height,
                                                                 std::optional<std::uint64_t> frame_count,
                                                                 double png_scale) {
  if (width <= 0 || height <= 0) return usage_error("depth prior: image size must be positive");
  if (!(png_scale > 0.0) || !std::isfinite(png_scale)) return usage_error("depth prior: PNG scale must be positive");
  auto files = list_depth_files(dir);
  if (!files) return files.error();
  if (frame_count && files->size() < *frame_count) {
    return input_error("depth prior: " + dir.string() + " has " + std::to_string(files->size()) +
                       " depth map(s), the source has " + std::to_string(*frame_count) + " frames");
  }
  std::unique_ptr<DepthFolderPrior> prior(new DepthFolderPrior(dir, std::move(*files), width, height, png_scale));
  const std::string& first = prior->files_.front();
  if (prior->file_is_png_.front() != 0) {
    auto file = open_for_reading(first);
    if (!file) return file.error();
    int w = 0;
    int h = 0;
    UNO_TRY(read_png_size(file->get(), first, &w, &h));
    UNO_TRY(prior->check_size(first, w, h));
  } else {
    auto bytes = file_bytes(first);
    if (!bytes) return bytes.error();
    if (*bytes != 4 * pixel_count(width, height)) {
      return input_error(first + ": " + std::to_string(*bytes) + " bytes, a " + std::to_string(width) + "x" +
                         std::to_string(height) + " float32 depth map has " +
                         std::to_string(4 * pixel_count(width, height)));
    }
  }
  return prior;
}

Status DepthFolderPrior::check_size(const std::string& path, int width, int height) const {
  if (width == width_ && height == height_) return ok_status();
  return input_error(path + ": depth map is " + std::to_string(width) + "x" + std::to_string(height) +
                     ", the images are " + std::to_string(width_) + "x" + std::to_string(height_));
}

Status DepthFolderPrior::load(const Frame& frame) {
  loaded_ = false;
  if (frame.index >= files_.size()) {
    return input_error("depth prior: no depth map for frame " + std::to_string(frame.index) + " (" + dir_.string() +
                       " has " + std::to_string(files_.size()) + ")");
  }
  const auto n = static_cast<std::size_t>(frame.index);
  UNO_TRY(file_is_png_[n] != 0 ? load_png(files_[n]) : load_f32(files_[n]));
  loaded_ = true;
  return ok_status();
}

Status DepthFolderPrior::load_png(const std::string& path) {
  auto file = open_for_reading(path);
  if (!file) return file.error();
  int w = 0;
  int h = 0;
  // png_codes_ already has width * height elements: the decoder's resize
  // to the same size does not allocate.
  UNO_TRY(decode_png_u16(file->get(), path, &png_codes_, &w, &h));
  UNO_TRY(check_size(path, w, h));
  const float scale = static_cast<float>(png_scale_);
  for (std::size_t i = 0; i < depth_.size(); ++i) {
    const std::uint16_t code = png_codes_[i];
    depth_[i] = code == kPngNoDepth || code == kPngSaturated ? 0.0f : static_cast<float>(code) * scale;
  }
  return ok_status();
}

Status DepthFolderPrior::load_f32(const std::string& path) {
  auto file = open_for_reading(path);
  if (!file) return file.error();
  const std::size_t read = std::fread(f32_bytes_.data(), 1, f32_bytes_.size(), file->get());
  // One more byte means the file is longer than one map.
  std::uint8_t extra = 0;
  if (read != f32_bytes_.size() || std::fread(&extra, 1, 1, file->get()) != 0) {
    return input_error(path + ": not a " + std::to_string(width_) + "x" + std::to_string(height_) +
                       " float32 depth map (wrong file size)");
  }
  for (std::size_t i = 0; i < depth_.size(); ++i) {
    const float value = std::bit_cast<float>(load_u32_le(f32_bytes_.data() + 4 * i));
    depth_[i] = std::isfinite(value) && value > 0.0f ? value : 0.0f;
  }
  return ok_status();
}

// Nearest pixel, not bilinear: at a depth edge an interpolated value would
// be a depth that no surface has.
std::optional<float> DepthFolderPrior::depth_at(float u_px, float v_px) const {
  if (!loaded_ || !(u_px > -0.5f) || !(v_px > -0.5f)) return std::nullopt;
  const int u = static_cast<int>(std::lround(u_px));
  const int v = static_cast<int>(std::lround(v_px));
  if (u >= width_ || v >= height_) return std::nullopt;
  const float depth = depth_[static_cast<std::size_t>(v) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(u)];
  if (!(depth > 0.0f)) return std::nullopt;
  return depth;
}

std::string DepthFolderPrior::describe() const {
  const bool png = !png_codes_.empty();
  const bool raw = !f32_bytes_.empty();
  std::string kinds = png && raw ? "16-bit PNG and float32" : png ? "16-bit PNG" : "float32";
  char scale[32];
  std::snprintf(scale, sizeof scale, "%g", png_scale_);
  if (png) kinds += std::string(" x ") + scale;
  return "depth folder " + dir_.string() + " (" + std::to_string(files_.size()) + " maps, " + kinds + ")";
}

}  // namespace uno::io
