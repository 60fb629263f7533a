#include "v4l2/mjpeg_decoder.hpp"

#include <csetjmp>
#include <cstdio>
#include <string>

// jpeglib.h needs size_t and FILE declared first.
#include <jpeglib.h>

namespace uno::platform {

struct MjpegDecoder::State {
  jpeg_decompress_struct cinfo{};
  jpeg_error_mgr errors{};
  std::jmp_buf on_error{};
  char message[JMSG_LENGTH_MAX] = {};
};

namespace {

// libjpeg reports fatal errors through error_exit, which must not return:
// jump back into decode(), which turns it into an Error.
[[noreturn]] void jump_on_error(j_common_ptr cinfo) {
  auto* state = static_cast<MjpegDecoder::State*>(cinfo->client_data);
  (*cinfo->err->format_message)(cinfo, state->message);
  std::longjmp(state->on_error, 1);
}

// Corrupt-data warnings (a camera's truncated frame) are errors here: a
// half-decoded image would feed the tracker garbage.
void fail_on_warning(j_common_ptr cinfo, int level) {
  if (level < 0) jump_on_error(cinfo);
}

}  // namespace

MjpegDecoder::MjpegDecoder() : state_(std::make_unique<State>()) {
  state_->cinfo.err = jpeg_std_error(&state_->errors);
  state_->errors.error_exit = jump_on_error;
  state_->errors.emit_message = fail_on_warning;
  state_->cinfo.client_data = state_.get();
  jpeg_create_decompress(&state_->cinfo);
}

MjpegDecoder::~MjpegDecoder() { jpeg_destroy_decompress(&state_->cinfo); }

Status MjpegDecoder::decode(const std::uint8_t* jpeg, std::size_t bytes, int width, int height, std::uint8_t* dst) {
  jpeg_decompress_struct& cinfo = state_->cinfo;
  // No C++ object with a destructor lives between setjmp and a longjmp.
  if (setjmp(state_->on_error) != 0) {
    jpeg_abort_decompress(&cinfo);
    return input_error(std::string("MJPEG frame: ") + state_->message);
  }
  jpeg_mem_src(&cinfo, jpeg, static_cast<unsigned long>(bytes));
  jpeg_read_header(&cinfo, TRUE);
  if (static_cast<int>(cinfo.image_width) != width || static_cast<int>(cinfo.image_height) != height) {
    jpeg_abort_decompress(&cinfo);
    return input_error("MJPEG frame is " + std::to_string(cinfo.image_width) + "x" + std::to_string(cinfo.image_height) +
                       ", the negotiated size is " + std::to_string(width) + "x" + std::to_string(height));
  }
  cinfo.out_color_space = JCS_GRAYSCALE;  // luma only: no colour conversion work
  jpeg_start_decompress(&cinfo);
  while (cinfo.output_scanline < cinfo.output_height) {
    JSAMPROW row = dst + static_cast<std::size_t>(cinfo.output_scanline) * static_cast<std::size_t>(width);
    jpeg_read_scanlines(&cinfo, &row, 1);
  }
  jpeg_finish_decompress(&cinfo);
  return ok_status();
}

}  // namespace uno::platform
