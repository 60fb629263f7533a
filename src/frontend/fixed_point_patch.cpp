#include "frontend/fixed_point_patch.hpp"

#include <cmath>

#include "frontend/kernels/frontend_kernels.hpp"

namespace uno {
FixedPointUv quantize_uv(const Vec2f& uv_px) {
  const float scale = static_cast<float>(kSubpixelOne);
  return {static_cast<std::int32_t>(std::floor(uv_px.x() * scale + 0.5f)),
          static_cast<std::int32_t>(std::floor(uv_px.y() * scale + 0.5f))};
}

Vec2f dequantize_uv(const FixedPointUv& uv) {
  const float inv_scale = 1.0f / static_cast<float>(kSubpixelOne);
  return {static_cast<float>(uv.u_q7) * inv_scale, static_cast<float>(uv.v_q7) * inv_scale};
}

void sample_patch(const ImageView& image, int border_px, const FixedPointUv& top_left, int cols, int rows,
                  std::int16_t* out) {
  frontend_kernels::active().sample_patch(image, border_px, top_left, cols, rows, out);
}

}  // namespace uno
