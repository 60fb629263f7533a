// Raw camera buffers -> 8-bit grey (the luma only: VO needs no colour).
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
// NV12: the Y plane is the first `height` rows; the UV plane is ignored.
void grey_from_nv12(const std::uint8_t* src, std::size_t bytes_per_line, int width, int height, std::uint8_t* dst);

// Bytes a buffer must hold for the conversion above to stay inside it.
std::size_t grey_source_bytes(std::size_t bytes_per_line, int height);

}  // namespace uno::platform
