#include "fixture_writers.hpp"

#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <fstream>

#include <jpeglib.h>

#include <gtest/gtest.h>

namespace uno::test {
namespace {

// libpng / libjpeg leave by longjmp: keep these frames free of C++ objects.
bool png_write_guarded(png_structp png, png_infop info, const PngFixture* f, std::FILE* file) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(f->width), static_cast<png_uint_32>(f->height), f->bit_depth,
               f->color_type, f->interlaced ? PNG_INTERLACE_ADAM7 : PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_color colors[256];
  if (f->color_type == PNG_COLOR_TYPE_PALETTE) {
    const int count = static_cast<int>(f->palette.size() / 3);
    for (int i = 0; i < count; ++i) colors[i] = {f->palette[3 * i], f->palette[3 * i + 1], f->palette[3 * i + 2]};
    png_set_PLTE(png, info, colors, count);
  }
  if (f->significant_bits > 0) {
    const auto bits = static_cast<png_byte>(f->significant_bits);
    png_color_8 sig{bits, bits, bits, bits, bits};  // red, green, blue, gray, alpha
    png_set_sBIT(png, info, &sig);
  }
  png_write_info(png, info);
  const std::size_t row_bytes = f->rows.size() / static_cast<std::size_t>(f->height);
  const int passes = png_set_interlace_handling(png);
  for (int pass = 0; pass < passes; ++pass) {
    for (int y = 0; y < f->height; ++y) png_write_row(png, f->rows.data() + static_cast<std::size_t>(y) * row_bytes);
  }
  png_write_end(png, nullptr);
  return true;
}

struct JpegTestErrors {
  jpeg_error_mgr base;
  std::jmp_buf jump;
};

[[noreturn]] void on_jpeg_test_error(j_common_ptr cinfo) {
  std::longjmp(reinterpret_cast<JpegTestErrors*>(cinfo->err)->jump, 1);
}

bool jpeg_write_guarded(jpeg_compress_struct* cinfo, JpegTestErrors* errors, std::FILE* file, int width, int height,
                        int components, const std::uint8_t* pixels, int quality) {
  if (setjmp(errors->jump)) return false;
  jpeg_create_compress(cinfo);
  jpeg_stdio_dest(cinfo, file);
  cinfo->image_width = static_cast<JDIMENSION>(width);
  cinfo->image_height = static_cast<JDIMENSION>(height);
  cinfo->input_components = components;
  cinfo->in_color_space = components == 1 ? JCS_GRAYSCALE : JCS_RGB;
  jpeg_set_defaults(cinfo);
  jpeg_set_quality(cinfo, quality, TRUE);
  jpeg_start_compress(cinfo, TRUE);
  while (cinfo->next_scanline < cinfo->image_height) {
    JSAMPROW row = const_cast<JSAMPROW>(pixels + static_cast<std::size_t>(cinfo->next_scanline) * width * components);
    jpeg_write_scanlines(cinfo, &row, 1);
  }
  jpeg_finish_compress(cinfo);
  return true;
}

}  // namespace

bool write_png_fixture(const std::filesystem::path& path, const PngFixture& fixture) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    ADD_FAILURE() << "cannot create " << path;
    return false;
  }
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const bool ok = png_write_guarded(png, info, &fixture, file);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  if (!ok) ADD_FAILURE() << "libpng could not write the fixture " << path;
  return ok;
}

bool write_jpeg_fixture(const std::filesystem::path& path, int width, int height, int components,
                        const std::vector<std::uint8_t>& pixels, int quality) {
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) {
    ADD_FAILURE() << "cannot create " << path;
    return false;
  }
  jpeg_compress_struct cinfo{};
  JpegTestErrors errors{};
  cinfo.err = jpeg_std_error(&errors.base);
  errors.base.error_exit = on_jpeg_test_error;
  const bool ok = jpeg_write_guarded(&cinfo, &errors, file, width, height, components, pixels.data(), quality);
  jpeg_destroy_compress(&cinfo);
  std::fclose(file);
  if (!ok) ADD_FAILURE() << "libjpeg could not write the fixture " << path;
  return ok;
}

void write_text_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

}  // namespace uno::test
