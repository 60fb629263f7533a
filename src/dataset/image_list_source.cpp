#include "dataset/image_list_source.hpp"

#include <utility>

#include "dataset/decimal_time.hpp"
#include "io/gray_conversion.hpp"
#include "uno/tools/image_io.hpp"

namespace uno::dataset {
namespace {

std::string frame_label(std::size_t index, const ImageEntry& entry) {
  return "frame " + std::to_string(index) + " (" + entry.path + ")";
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

Result<std::unique_ptr<ImageListSource>> ImageListSource::create(const Camera& camera, std::vector<ImageEntry> frames,
                                                                 std::string description) {
  if (frames.empty()) return input_error(description + ": no frames");
  for (std::size_t i = 1; i < frames.size(); ++i) {
    if (frames[i].t_ns <= frames[i - 1].t_ns) {
      return input_error(description + ": " + frame_label(i, frames[i]) + " at " + format_seconds(frames[i].t_ns) +
                         " s does not come after frame " + std::to_string(i - 1) + " at " +
                         format_seconds(frames[i - 1].t_ns) + " s");
    }
  }
  // One scale for every frame, from the first: per frame, the brightness
  // would jump whenever the brightest pixel crossed a power of two. A first
  // frame that cannot be read keeps the default; its decode says why.
  const Result<int> measured = read_sample_bits(frames.front().path);
  const int sample_bits = measured.ok() ? *measured : io::kFullSampleBits;
  return std::unique_ptr<ImageListSource>(
      new ImageListSource(camera, std::move(frames), std::move(description), sample_bits));
}

ImageListSource::ImageListSource(const Camera& camera, std::vector<ImageEntry> frames, std::string description,
                                 int sample_bits)
    : camera_(camera), frames_(std::move(frames)), description_(std::move(description)), sample_bits_(sample_bits) {
  image_.reserve(static_cast<std::size_t>(camera_.width()) * static_cast<std::size_t>(camera_.height()));
}

Result<std::optional<Frame>> ImageListSource::next() {
  if (next_index_ >= frames_.size()) return std::optional<Frame>{};
  const std::size_t index = next_index_++;
  const ImageEntry& entry = frames_[index];
  const Status decoded = read_gray_image(entry.path, &image_, sample_bits_);
  if (!decoded.ok()) {
    // The decoder's messages usually start with the path already.
    const std::string& reason = decoded.error().message;
    const bool names_file = reason.find(entry.path) != std::string::npos;
    return Error{decoded.error().code,
                 (names_file ? "frame " + std::to_string(index) : frame_label(index, entry)) + ": " + reason};
  }
  if (image_.width() != camera_.width() || image_.height() != camera_.height()) {
    return input_error(frame_label(index, entry) + ": image is " + size_text(image_.width(), image_.height()) +
                       ", the calibration is for " + size_text(camera_.width(), camera_.height()));
  }
  return std::optional<Frame>(Frame{index, entry.t_ns, image_.view()});
}

}  // namespace uno::dataset
