// Public image entry points: open, sniff the format, hand to the codec.
#include "uno/tools/image_io.hpp"

#include "io/c_file.hpp"
#include "io/gray_conversion.hpp"
#include "io/image_format.hpp"
#include "io/jpeg_codec.hpp"
#include "io/png_codec.hpp"

namespace uno {

namespace {

Status decode_gray(const std::string& path, int sample_bits, Image* gray) {
  auto file = io::open_for_reading(path);
  if (!file.ok()) return file.error();
  const auto format = io::sniff_image_format(file->get(), path);
  if (!format.ok()) return format.error();
  if (*format == io::ImageFormat::kPng) return io::decode_png_gray(file->get(), path, sample_bits, gray);
  return io::decode_jpeg_gray(file->get(), path, gray);
}

}  // namespace

Status read_gray_image(const std::string& path, Image* gray) {
  return read_gray_image(path, gray, io::kFullSampleBits);
}

Status read_gray_image(const std::string& path, Image* gray, int sample_bits) {
  if (sample_bits < 8 || sample_bits > io::kFullSampleBits) {
    gray->resize(0, 0);
    return usage_error(path + ": sample bits " + std::to_string(sample_bits) + " outside 8..16");
  }
  Status decoded = decode_gray(path, sample_bits, gray);
  // A failed read leaves an empty image (storage kept), never the previous
  // frame: a caller that ignores the Status must not process stale pixels.
  if (!decoded.ok()) gray->resize(0, 0);
  return decoded;
}

Result<int> read_sample_bits(const std::string& path) {
  auto file = io::open_for_reading(path);
  if (!file.ok()) return file.error();
  const auto format = io::sniff_image_format(file->get(), path);
  if (!format.ok()) return format.error();
  int bits = io::kFullSampleBits;
  if (*format == io::ImageFormat::kPng) UNO_TRY(io::read_png_sample_bits(file->get(), path, &bits));
  return bits;
}

Status read_image_size(const std::string& path, int* width, int* height) {
  auto file = io::open_for_reading(path);
  if (!file.ok()) return file.error();
  const auto format = io::sniff_image_format(file->get(), path);
  if (!format.ok()) return format.error();
  if (*format == io::ImageFormat::kPng) return io::read_png_size(file->get(), path, width, height);
  return io::read_jpeg_size(file->get(), path, width, height);
}

Status read_u16_png(const std::string& path, std::vector<std::uint16_t>* values, int* width, int* height) {
  auto file = io::open_for_reading(path);
  if (!file.ok()) return file.error();
  const auto format = io::sniff_image_format(file->get(), path);
  if (!format.ok()) return format.error();
  if (*format != io::ImageFormat::kPng) return input_error(path + ": expected a 16-bit PNG, found JPEG data");
  return io::decode_png_u16(file->get(), path, values, width, height);
}

Status write_gray_png(const std::string& path, const ImageView& image) { return io::encode_png_gray(path, image); }

}  // namespace uno
