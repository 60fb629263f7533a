// MJPEG camera frames -> 8-bit grey, with libjpeg-turbo (Debian's
// libjpeg62-turbo: already a dependency for JPEG datasets, SIMD-accelerated,
// and it decodes only the luma when asked for grey, which is all VO needs).
//
// The decompressor is created once (open). libjpeg itself still takes its
// per-image working memory from malloc inside jpeg_start_decompress: MJPEG
// is the one capture format whose per-frame path allocates (platform/v4l2/README.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "uno/result.hpp"

namespace uno::platform {

class MjpegDecoder {
 public:
  MjpegDecoder();
  ~MjpegDecoder();
  MjpegDecoder(const MjpegDecoder&) = delete;
  MjpegDecoder& operator=(const MjpegDecoder&) = delete;

  // Decodes one JPEG of exactly width x height into dst (stride = width).
  // A corrupt or differently sized image is an error; dst is then undefined.
  Status decode(const std::uint8_t* jpeg, std::size_t bytes, int width, int height, std::uint8_t* dst);

  struct State;  // libjpeg's structs (mjpeg_decoder.cpp); named by its error callbacks

 private:
  std::unique_ptr<State> state_;
};

}  // namespace uno::platform
