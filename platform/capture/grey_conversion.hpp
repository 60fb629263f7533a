// Raw camera buffers -> 8-bit grey (the luma only: VO needs no colour),
// shared by the V4L2 and the libcamera adapters.
// Each function writes width x height pixels into dst (stride = width),
// reads bytes_per_line per source row (the driver's padding included), and
// never allocates: they run per frame on the capture thread.
#pragma once

#include <cstddef>
#include <cstdint>

namespace uno::platform {

// GREY: a row-by-row copy.
void grey_from_grey(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);
// YUYV (Y0 U Y1 V): the even bytes.
void grey_from_yuyv(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);
// UYVY (U Y0 V Y1): the odd bytes.
void grey_from_uyvy(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);
// 24-bit colour, bytes R, G, B (libcamera's BGR888) or B, G, R (its RGB888):
// uno's BT.601 integer luma (uno/luma.hpp), the one the PNG decoder uses.
void grey_from_rgb_bytes(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);
void grey_from_bgr_bytes(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);
// NV12: the Y plane is the first `height` rows; the UV plane is ignored.
void grey_from_nv12(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);

// Bytes a buffer must hold for the conversion above to stay inside it, for
// rows of row_bytes (width x the format's bytes per pixel): whole lines, and
// never less than the last row's pixels, also when a driver reports a
// bytes_per_line below row_bytes.
std::size_t grey_source_bytes(std::size_t bytes_per_line, std::size_t row_bytes, int height);

}  // namespace uno::platform
