#include "io/jpeg_codec.hpp"

#include <sys/stat.h>

// jpeglib.h needs FILE and size_t declared first.
#include <csetjmp>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <optional>

#include <jerror.h>
#include <jpeglib.h>

#include "io/image_limits.hpp"

namespace uno::io {
namespace {

// libjpeg hands callbacks its jpeg_error_mgr*; the extension follows it in
// the same standard-layout struct so the callbacks can reach it.
struct JpegErrors {
  jpeg_error_mgr base;
  std::jmp_buf jump;
  bool truncated = false;
  char message[JMSG_LENGTH_MAX] = {};
};

JpegErrors* errors_of(j_common_ptr cinfo) { return reinterpret_cast<JpegErrors*>(cinfo->err); }

[[noreturn]] void on_jpeg_error(j_common_ptr cinfo) {
  JpegErrors* errors = errors_of(cinfo);
  (*cinfo->err->format_message)(cinfo, errors->message);
  std::longjmp(errors->jump, 1);
}

// libjpeg treats a short file or damaged entropy data as a warning and
// fills the rest of the image with grey; for odometry that is a corrupt
// frame, so those warnings are promoted to errors. Only stray bytes between
// markers, which some cameras write, are tolerated: they change no pixel.
void on_jpeg_message(j_common_ptr cinfo, int level) {
  const bool warning = level < 0;
  if (!warning || cinfo->err->msg_code == JWRN_EXTRANEOUS_DATA) return;
  if (cinfo->err->msg_code == JWRN_JPEG_EOF) errors_of(cinfo)->truncated = true;
  on_jpeg_error(cinfo);
}

// ---- guards: the only frames a libjpeg longjmp lands in ---------------------

// jpeg_create_decompress itself may fail (out of memory) through error_exit.
bool guarded_create(j_decompress_ptr cinfo, std::FILE* file) {
  if (setjmp(errors_of(reinterpret_cast<j_common_ptr>(cinfo))->jump)) return false;
  jpeg_create_decompress(cinfo);
  jpeg_stdio_src(cinfo, file);
  return true;
}

bool guarded_read_header(j_decompress_ptr cinfo) {
  if (setjmp(errors_of(reinterpret_cast<j_common_ptr>(cinfo))->jump)) return false;
  jpeg_read_header(cinfo, TRUE);
  return true;
}

bool guarded_start_gray(j_decompress_ptr cinfo) {
  if (setjmp(errors_of(reinterpret_cast<j_common_ptr>(cinfo))->jump)) return false;
  cinfo->out_color_space = JCS_GRAYSCALE;
  cinfo->dct_method = JDCT_ISLOW;
  jpeg_start_decompress(cinfo);
  return true;
}

bool guarded_read_scanlines(j_decompress_ptr cinfo, std::uint8_t* rows, std::size_t row_stride) {
  if (setjmp(errors_of(reinterpret_cast<j_common_ptr>(cinfo))->jump)) return false;
  while (cinfo->output_scanline < cinfo->output_height) {
    JSAMPROW row = rows + static_cast<std::size_t>(cinfo->output_scanline) * row_stride;
    jpeg_read_scanlines(cinfo, &row, 1);
  }
  jpeg_finish_decompress(cinfo);
  return true;
}

// Bytes in `file` when it is a regular file (nothing to bound for a pipe).
std::optional<std::uint64_t> regular_file_bytes(std::FILE* file) {
  struct stat st {};
  if (fstat(fileno(file), &st) != 0 || !S_ISREG(st.st_mode)) return std::nullopt;
  return static_cast<std::uint64_t>(st.st_size);
}

// The fewest bytes the entropy-coded data of a whole image can take: a
// Huffman code is at least 1 bit, and every 8x8 block of every component
// has its DC difference coded (sequential and progressive alike).
// Arithmetic coding has no such floor.
std::optional<std::uint64_t> least_entropy_bytes(const jpeg_decompress_struct& cinfo) {
  if (cinfo.arith_code) return std::nullopt;
  std::uint64_t blocks = 0;
  for (int c = 0; c < cinfo.num_components; ++c) {
    blocks += static_cast<std::uint64_t>(cinfo.comp_info[c].width_in_blocks) * cinfo.comp_info[c].height_in_blocks;
  }
  return blocks / 8;
}

// ---- the decoder --------------------------------------------------------------

class JpegDecoder {
 public:
  explicit JpegDecoder(std::FILE* file) : file_(file) {
    cinfo_.err = jpeg_std_error(&errors_.base);
    errors_.base.error_exit = on_jpeg_error;
    errors_.base.emit_message = on_jpeg_message;
    created_ = guarded_create(&cinfo_, file);
  }
  ~JpegDecoder() { jpeg_destroy_decompress(&cinfo_); }
  JpegDecoder(const JpegDecoder&) = delete;
  JpegDecoder& operator=(const JpegDecoder&) = delete;

  Status read_header(const std::string& path) {
    if (!created_) return runtime_error(path + ": libjpeg could not create a decoder (" + errors_.message + ")");
    if (!guarded_read_header(&cinfo_)) return failure(path);
    if (!image_size_supported(cinfo_.image_width, cinfo_.image_height)) {
      return input_error(path + ": unsupported JPEG size " + std::to_string(cinfo_.image_width) + "x" +
                         std::to_string(cinfo_.image_height) + " (each side at most " +
                         std::to_string(kMaxImageSidePx) + " px)");
    }
    // A header claiming far more pixels than the file can hold is refused
    // before its frame is allocated (a 368-byte file claimed 14864x8968:
    // 133 MB cleared, then "premature end"; issue 28's fuzzing).
    const std::optional<std::uint64_t> file_bytes = regular_file_bytes(file_);
    const std::optional<std::uint64_t> least_bytes = least_entropy_bytes(cinfo_);
    if (file_bytes && least_bytes && *file_bytes < *least_bytes) {
      return input_error(path + ": truncated JPEG (" + std::to_string(width()) + "x" + std::to_string(height()) +
                         " needs at least " + std::to_string(*least_bytes) + " bytes of image data, the file has " +
                         std::to_string(*file_bytes) + ")");
    }
    return ok_status();
  }

  Status decode_gray(const std::string& path, Image* gray) {
    if (!guarded_start_gray(&cinfo_)) return failure(path);
    if (cinfo_.output_components != 1) {
      return input_error(path + ": JPEG did not decode to one grey channel");
    }
    gray->resize(width(), height());
    if (!guarded_read_scanlines(&cinfo_, gray->data(), static_cast<std::size_t>(width()))) return failure(path);
    return ok_status();
  }

  int width() const { return static_cast<int>(cinfo_.image_width); }
  int height() const { return static_cast<int>(cinfo_.image_height); }

 private:
  Error failure(const std::string& path) const {
    if (errors_.truncated) return input_error(path + ": truncated JPEG (" + errors_.message + ")");
    return input_error(path + ": corrupt or unsupported JPEG (" + errors_.message + ")");
  }

  std::FILE* file_;  // not owned
  JpegErrors errors_{};
  jpeg_decompress_struct cinfo_{};
  bool created_ = false;
};

}  // namespace

Status decode_jpeg_gray(std::FILE* file, const std::string& path, Image* gray) {
  JpegDecoder decoder(file);
  Status decoded = decoder.read_header(path);
  if (decoded.ok()) decoded = decoder.decode_gray(path, gray);
  // Never hand out a half-decoded frame as an image.
  if (!decoded.ok()) gray->resize(0, 0);
  return decoded;
}

Status read_jpeg_size(std::FILE* file, const std::string& path, int* width, int* height) {
  JpegDecoder decoder(file);
  UNO_TRY(decoder.read_header(path));
  *width = decoder.width();
  *height = decoder.height();
  return ok_status();
}

}  // namespace uno::io
