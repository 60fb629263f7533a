#include "io/png_codec.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <vector>

#include <png.h>

#include "io/c_file.hpp"
#include "io/gray_conversion.hpp"
#include "io/image_limits.hpp"

namespace uno::io {
namespace {

constexpr std::size_t kPngMessageBytes = 256;

// Shared with libpng as both its io pointer and its error pointer; plain
// data, so a longjmp may leave it at any point.
struct PngChannel {
  std::FILE* file = nullptr;
  bool truncated = false;
  char message[kPngMessageBytes] = {};
};

[[noreturn]] void on_png_error(png_structp png, png_const_charp message) {
  auto* channel = static_cast<PngChannel*>(png_get_error_ptr(png));
  std::snprintf(channel->message, sizeof channel->message, "%s", message);
  png_longjmp(png, 1);
}

// Warnings (unknown chunks, odd colour profiles, bad ancillary CRCs) leave
// the pixels intact; printing them would only clutter a replay log.
void on_png_warning(png_structp /*png*/, png_const_charp /*message*/) {}

// libpng's own stdio reader cannot tell a short file from a corrupt one.
void read_png_bytes(png_structp png, png_bytep out, std::size_t count) {
  auto* channel = static_cast<PngChannel*>(png_get_io_ptr(png));
  if (std::fread(out, 1, count, channel->file) != count) {
    channel->truncated = true;
    png_error(png, "unexpected end of file");
  }
}

// ---- guards: the only frames a libpng longjmp lands in ----------------------

bool guarded_read_info(png_structp png, png_infop info) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  return true;
}

// Expands palettes and sub-byte grey so rows hold 1..4 channels of 8- or
// 16-bit samples. Transparency (tRNS) is deliberately not expanded.
bool guarded_configure(png_structp png, png_infop info, bool expand, int* passes) {
  if (setjmp(png_jmpbuf(png))) return false;
  if (expand) {
    const png_byte color_type = png_get_color_type(png, info);
    if (color_type == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
    if (color_type == PNG_COLOR_TYPE_GRAY && png_get_bit_depth(png, info) < 8) png_set_expand_gray_1_2_4_to_8(png);
  }
  *passes = png_set_interlace_handling(png);
  png_read_update_info(png, info);
  return true;
}

// Row y of every pass lands at rows + y * row_stride; interlaced passes
// fill in the pixels the earlier passes left out.
bool guarded_read_rows(png_structp png, png_bytep rows, std::size_t row_stride, png_uint_32 height, int passes) {
  if (setjmp(png_jmpbuf(png))) return false;
  for (int pass = 0; pass < passes; ++pass) {
    for (png_uint_32 y = 0; y < height; ++y) png_read_row(png, rows + y * row_stride, nullptr);
  }
  return true;
}

// Non-interlaced colour: one scratch row, converted as soon as it is read.
struct GrayRowTarget {
  std::uint8_t* gray = nullptr;
  std::size_t gray_stride = 0;
  int width = 0;
  int channels = 0;
  int bytes_per_sample = 0;
  int sample_bits = kFullSampleBits;
};

bool guarded_read_rows_to_gray(png_structp png, png_bytep scratch_row, png_uint_32 height,
                               const GrayRowTarget* target) {
  if (setjmp(png_jmpbuf(png))) return false;
  for (png_uint_32 y = 0; y < height; ++y) {
    png_read_row(png, scratch_row, nullptr);
    row_to_gray(scratch_row, target->width, target->channels, target->bytes_per_sample, target->sample_bits,
                target->gray + y * target->gray_stride);
  }
  return true;
}

// Reads the trailing chunks too: a file cut after its last row is still a
// damaged copy, and better reported than silently used.
bool guarded_read_end(png_structp png) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_end(png, nullptr);
  return true;
}

// ---- the decoder --------------------------------------------------------------

class PngDecoder {
 public:
  explicit PngDecoder(std::FILE* file) {
    channel_.file = file;
    png_ = png_create_read_struct(PNG_LIBPNG_VER_STRING, &channel_, on_png_error, on_png_warning);
    if (png_ != nullptr) {
      info_ = png_create_info_struct(png_);
      png_set_read_fn(png_, &channel_, read_png_bytes);
    }
  }
  ~PngDecoder() { png_destroy_read_struct(&png_, info_ != nullptr ? &info_ : nullptr, nullptr); }
  PngDecoder(const PngDecoder&) = delete;
  PngDecoder& operator=(const PngDecoder&) = delete;

  // Reads the chunks before the pixel data and checks the size.
  Status read_header(const std::string& path) {
    if (png_ == nullptr || info_ == nullptr) return runtime_error(path + ": libpng could not allocate a decoder");
    if (!guarded_read_info(png_, info_)) return failure(path);
    if (!image_size_supported(width(), height())) {
      return input_error(path + ": unsupported PNG size " + std::to_string(png_get_image_width(png_, info_)) + "x" +
                         std::to_string(png_get_image_height(png_, info_)) + " (each side at most " +
                         std::to_string(kMaxImageSidePx) + " px)");
    }
    return ok_status();
  }

  Status configure(const std::string& path, bool expand) {
    if (!guarded_configure(png_, info_, expand, &passes_)) return failure(path);
    return ok_status();
  }

  Status read_rows(const std::string& path, std::uint8_t* rows, std::size_t row_stride) {
    if (!guarded_read_rows(png_, rows, row_stride, png_get_image_height(png_, info_), passes_)) return failure(path);
    return ok_status();
  }

  Status read_rows_to_gray(const std::string& path, std::uint8_t* scratch_row, const GrayRowTarget& target) {
    if (!guarded_read_rows_to_gray(png_, scratch_row, png_get_image_height(png_, info_), &target)) {
      return failure(path);
    }
    return ok_status();
  }

  Status read_end(const std::string& path) {
    if (!guarded_read_end(png_)) return failure(path);
    return ok_status();
  }

  int width() const { return static_cast<int>(png_get_image_width(png_, info_)); }
  int height() const { return static_cast<int>(png_get_image_height(png_, info_)); }
  int bit_depth() const { return png_get_bit_depth(png_, info_); }
  int color_type() const { return png_get_color_type(png_, info_); }
  int channels() const { return png_get_channels(png_, info_); }
  std::size_t row_bytes() const { return png_get_rowbytes(png_, info_); }
  // The sBIT chunk's significant bits (the largest over the colours), 0 without one.
  int declared_bits() const {
    png_color_8p bits = nullptr;
    if ((png_get_sBIT(png_, info_, &bits) & PNG_INFO_sBIT) == 0 || bits == nullptr) return 0;
    if ((color_type() & PNG_COLOR_MASK_COLOR) == 0) return bits->gray;
    return std::max({bits->red, bits->green, bits->blue});
  }
  int passes() const { return passes_; }

 private:
  Error failure(const std::string& path) const {
    if (channel_.truncated) return input_error(path + ": truncated PNG (unexpected end of file)");
    return input_error(path + ": corrupt PNG (" + channel_.message + ")");
  }

  PngChannel channel_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
  int passes_ = 1;
};

std::string describe_png_layout(int color_type, int bit_depth) {
  const char* kind = "unknown colour type";
  switch (color_type) {
    case PNG_COLOR_TYPE_GRAY: kind = "grey"; break;
    case PNG_COLOR_TYPE_GRAY_ALPHA: kind = "grey+alpha"; break;
    case PNG_COLOR_TYPE_RGB: kind = "RGB"; break;
    case PNG_COLOR_TYPE_RGB_ALPHA: kind = "RGBA"; break;
    case PNG_COLOR_TYPE_PALETTE: kind = "palette"; break;
    default: break;
  }
  return std::to_string(bit_depth) + "-bit " + kind;
}

std::size_t rows_to_hold(std::size_t bytes, int width) {
  const auto w = static_cast<std::size_t>(width);
  return (bytes + w - 1) / w;
}

// Decodes once the header is read. Anything but 8-bit grey needs room for
// the decoded samples; it is borrowed from the tail of `gray` (rows past
// `height`), so a sequence of same-sized frames allocates only once.
Status decode_gray_pixels(PngDecoder& decoder, const std::string& path, int sample_bits, Image* gray) {
  UNO_TRY(decoder.configure(path, /*expand=*/true));
  const int width = decoder.width();
  const int height = decoder.height();
  const int bit_depth = decoder.bit_depth();
  if (bit_depth != 8 && bit_depth != 16) {
    return input_error(path + ": unsupported PNG bit depth " + std::to_string(bit_depth));
  }
  if (decoder.channels() == 1 && bit_depth == 8) {
    gray->resize(width, height);
    return decoder.read_rows(path, gray->data(), static_cast<std::size_t>(width));
  }
  const std::size_t row_bytes = decoder.row_bytes();
  const bool interlaced = decoder.passes() > 1;
  // Interlaced passes revisit every row, so all decoded rows must be kept.
  const std::size_t scratch_bytes = interlaced ? row_bytes * static_cast<std::size_t>(height) : row_bytes;
  gray->resize(width, height + static_cast<int>(rows_to_hold(scratch_bytes, width)));
  std::uint8_t* scratch = gray->row(height);
  GrayRowTarget target{gray->data(), static_cast<std::size_t>(width), width, decoder.channels(), bit_depth / 8,
                       sample_bits};
  if (!interlaced) return decoder.read_rows_to_gray(path, scratch, target);
  UNO_TRY(decoder.read_rows(path, scratch, row_bytes));
  for (int y = 0; y < height; ++y) {
    row_to_gray(scratch + static_cast<std::size_t>(y) * row_bytes, width, target.channels, target.bytes_per_sample,
                sample_bits, gray->row(y));
  }
  return ok_status();
}

// ---- the encoder --------------------------------------------------------------

bool guarded_write_gray(png_structp png, png_infop info, const ImageView* image) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image->width), static_cast<png_uint_32>(image->height), 8,
               PNG_COLOR_TYPE_GRAY, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image->height; ++y) png_write_row(png, image->row(y));
  png_write_end(png, nullptr);
  return true;
}

class PngEncoder {
 public:
  explicit PngEncoder(std::FILE* file) {
    channel_.file = file;
    png_ = png_create_write_struct(PNG_LIBPNG_VER_STRING, &channel_, on_png_error, on_png_warning);
    if (png_ != nullptr) {
      info_ = png_create_info_struct(png_);
      png_init_io(png_, file);
    }
  }
  ~PngEncoder() { png_destroy_write_struct(&png_, info_ != nullptr ? &info_ : nullptr); }
  PngEncoder(const PngEncoder&) = delete;
  PngEncoder& operator=(const PngEncoder&) = delete;

  Status write(const std::string& path, const ImageView& image) {
    if (png_ == nullptr || info_ == nullptr) return runtime_error(path + ": libpng could not allocate an encoder");
    if (!guarded_write_gray(png_, info_, &image)) {
      return runtime_error(path + ": PNG write failed (" + channel_.message + ")");
    }
    return ok_status();
  }

 private:
  PngChannel channel_;
  png_structp png_ = nullptr;
  png_infop info_ = nullptr;
};

Status write_and_close(CFile file, const std::string& path, const ImageView& image) {
  {
    PngEncoder encoder(file.get());
    UNO_TRY(encoder.write(path, image));
  }
  // Buffered bytes reach the disk only here; a full disk shows up now.
  if (std::fclose(file.release()) != 0) return runtime_error(path + ": PNG write failed while closing the file");
  return ok_status();
}

}  // namespace

Status decode_png_gray(std::FILE* file, const std::string& path, int sample_bits, Image* gray) {
  PngDecoder decoder(file);
  Status decoded = decoder.read_header(path);
  if (decoded.ok()) decoded = decode_gray_pixels(decoder, path, sample_bits, gray);
  if (decoded.ok()) decoded = decoder.read_end(path);
  // Drop the scratch rows; a failure leaves no half-decoded frame behind.
  gray->resize(decoded.ok() ? decoder.width() : 0, decoded.ok() ? decoder.height() : 0);
  return decoded;
}

Status read_png_size(std::FILE* file, const std::string& path, int* width, int* height) {
  PngDecoder decoder(file);
  UNO_TRY(decoder.read_header(path));
  *width = decoder.width();
  *height = decoder.height();
  return ok_status();
}

Status read_png_sample_bits(std::FILE* file, const std::string& path, int* sample_bits) {
  PngDecoder decoder(file);
  UNO_TRY(decoder.read_header(path));
  *sample_bits = kFullSampleBits;
  if (decoder.bit_depth() != 16) return ok_status();
  if (const int declared = decoder.declared_bits(); declared > 0) {
    *sample_bits = std::clamp(declared, 8, kFullSampleBits);
    return ok_status();
  }
  UNO_TRY(decoder.configure(path, /*expand=*/true));
  std::vector<std::uint8_t> rows(decoder.row_bytes() * static_cast<std::size_t>(decoder.height()));
  UNO_TRY(decoder.read_rows(path, rows.data(), decoder.row_bytes()));
  const int channels = decoder.channels();
  const bool alpha = channels == 2 || channels == 4;  // opacity, not light: left out
  unsigned largest = 0;
  for (std::size_t i = 0; 2 * i + 1 < rows.size(); ++i) {
    if (alpha && i % static_cast<std::size_t>(channels) == static_cast<std::size_t>(channels - 1)) continue;
    largest = std::max(largest, (static_cast<unsigned>(rows[2 * i]) << 8) | rows[2 * i + 1]);
  }
  // Rounded up to an even width (10, 12, 14 bits: what sensors deliver), so
  // a frame whose brightest pixel is 3000 of 4095 still reads as 12-bit.
  const int bits = std::bit_width(largest);
  *sample_bits = std::clamp(bits + (bits & 1), 8, kFullSampleBits);
  return ok_status();
}

Status decode_png_u16(std::FILE* file, const std::string& path, std::vector<std::uint16_t>* values, int* width,
                      int* height) {
  PngDecoder decoder(file);
  UNO_TRY(decoder.read_header(path));
  if (decoder.color_type() != PNG_COLOR_TYPE_GRAY || decoder.bit_depth() != 16) {
    return input_error(path + ": expected a 16-bit single-channel PNG, got " +
                       describe_png_layout(decoder.color_type(), decoder.bit_depth()));
  }
  UNO_TRY(decoder.configure(path, /*expand=*/false));
  const int w = decoder.width();
  const int h = decoder.height();
  values->resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  // Rows are decoded as big-endian bytes into the output itself, then each
  // sample is reassembled in place: endian-independent and copy-free.
  auto* bytes = reinterpret_cast<std::uint8_t*>(values->data());
  Status decoded = decoder.read_rows(path, bytes, static_cast<std::size_t>(w) * sizeof(std::uint16_t));
  if (decoded.ok()) decoded = decoder.read_end(path);
  if (!decoded.ok()) {
    values->clear();
    return decoded;
  }
  for (std::size_t i = 0; i < values->size(); ++i) {
    const std::uint8_t hi = bytes[2 * i];
    const std::uint8_t lo = bytes[2 * i + 1];
    (*values)[i] = static_cast<std::uint16_t>((hi << 8) | lo);
  }
  *width = w;
  *height = h;
  return ok_status();
}

Status encode_png_gray(const std::string& path, const ImageView& image) {
  if (image.empty() || image.stride_bytes < image.width) {
    return usage_error(path + ": cannot write an empty image or one with stride < width");
  }
  if (!image_size_supported(image.width, image.height)) {
    return usage_error(path + ": image size " + std::to_string(image.width) + "x" + std::to_string(image.height) +
                       " exceeds the supported " + std::to_string(kMaxImageSidePx) + " px per side");
  }
  auto file = open_for_writing(path);
  if (!file.ok()) return file.error();
  Status written = write_and_close(std::move(*file), path, image);
  if (!written.ok()) {
    std::error_code ec;
    std::filesystem::remove(path, ec);  // a partial PNG would look valid to a directory listing
  }
  return written;
}

}  // namespace uno::io
