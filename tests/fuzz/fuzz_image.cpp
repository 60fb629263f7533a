// Image files through uno's codecs (PNG: libpng, JPEG: libjpeg-turbo, told
// apart by their magic bytes): the grey decoder, the size reader and the
// 16-bit depth reader, one after the other into the same Image (the
// decoder reuses its storage).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "fuzz_support.hpp"
#include "uno/tools/image_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = uno::fuzz::input_file("image", data, size);
  static uno::Image gray;
  (void)uno::read_gray_image(path, &gray);
  int width = 0;
  int height = 0;
  (void)uno::read_image_size(path, &width, &height);
  std::vector<std::uint16_t> depth;
  (void)uno::read_u16_png(path, &depth, &width, &height);
  return 0;
}
