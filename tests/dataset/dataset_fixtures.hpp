// Tiny dataset folders written by the tests: a few small PNGs whose pixels
// say which frame they are, and the text files of each layout.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "uno/frame.hpp"
#include "uno/image.hpp"
#include "uno/tools/image_io.hpp"

namespace uno::test {

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

// A pattern unique to `frame` (and varying over x and y), so that a frame
// read back can be told from its neighbours pixel by pixel.
inline Image frame_pattern(int frame, int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.at(x, y) = static_cast<std::uint8_t>(frame * 40 + x * 3 + y * 7);
  }
  return image;
}

inline void write_frame_png(const std::filesystem::path& path, int frame, int width, int height) {
  std::filesystem::create_directories(path.parent_path());
  const Image image = frame_pattern(frame, width, height);
  const Status written = write_gray_png(path.string(), image.view());
  ASSERT_TRUE(written.ok()) << written.error().message;
}

// Number of pixels where a decoded frame differs from frame_pattern(frame).
inline int pattern_mismatches(const Frame& decoded, int frame) {
  const Image expected = frame_pattern(frame, decoded.image.width, decoded.image.height);
  int mismatches = 0;
  for (int y = 0; y < decoded.image.height; ++y) {
    for (int x = 0; x < decoded.image.width; ++x) mismatches += decoded.image.at(x, y) != expected.at(x, y);
  }
  return mismatches;
}

}  // namespace uno::test
