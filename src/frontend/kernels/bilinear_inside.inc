// Bilinear sample at a position whose 2x2 neighbourhood is inside the
// image (x, y >= 0, so truncation is the floor, without a libm call).
// Double arithmetic, one IEEE operation per source operation, so every
// copy gives the same bits.
//
// Included inside an unnamed namespace by each user (the affine refiner
// and each kernel set's affine_warp_sums.cpp), so every copy has internal
// linkage: the one an instruction-set file compiles for AVX2 or NEON can
// never be the copy the linker keeps for baseline callers (an ODR clash a
// header inline function would invite). Includes nothing: its user has
// ImageView and <cstdint> (frontend_kernels.hpp) before it.
double bilinear_inside(const ImageView& image, double x, double y) {
  const int ix = static_cast<int>(x);
  const int iy = static_cast<int>(y);
  const double ax = x - ix;
  const double ay = y - iy;
  const std::uint8_t* r0 = image.row(iy) + ix;
  const std::uint8_t* r1 = r0 + image.stride_bytes;
  const double top = (1.0 - ax) * r0[0] + ax * r0[1];
  const double bottom = (1.0 - ax) * r1[0] + ax * r1[1];
  return (1.0 - ay) * top + ay * bottom;
}
