// Writers for test fixtures in layouts uno itself never writes (colour,
// 16-bit, palette, interlaced PNG; JPEG), built on libpng / libjpeg
// directly so the decoder is checked against the reference encoders.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace uno::test {

struct PngFixture {
  int width = 0;
  int height = 0;
  int color_type = 0;  // PNG_COLOR_TYPE_*
  int bit_depth = 8;
  bool interlaced = false;
  int significant_bits = 0;           // an sBIT chunk for every channel when > 0
  std::vector<std::uint8_t> rows;     // packed rows as PNG stores them (16-bit big-endian)
  std::vector<std::uint8_t> palette;  // RGB triplets, palette images only
};

// False (with a gtest failure) if libpng refused.
bool write_png_fixture(const std::filesystem::path& path, const PngFixture& fixture);

// components: 1 (grey) or 3 (RGB, stored as YCbCr as every camera does).
bool write_jpeg_fixture(const std::filesystem::path& path, int width, int height, int components,
                        const std::vector<std::uint8_t>& pixels, int quality);

void write_text_file(const std::filesystem::path& path, const std::string& text);
std::vector<std::uint8_t> read_bytes(const std::filesystem::path& path);
void write_bytes(const std::filesystem::path& path, const std::vector<std::uint8_t>& bytes);

}  // namespace uno::test
