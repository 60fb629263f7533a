#include "backend/photometric_point_selector.hpp"

#include <cmath>

namespace uno {

int select_gradient_pixels(const ImageView& image, int margin_px, std::span<Vec2> out_px) {
  const int budget = static_cast<int>(out_px.size());
  const int x0 = margin_px, y0 = margin_px;
  const int w = image.width - 2 * margin_px, h = image.height - 2 * margin_px;
  if (budget <= 0 || w <= 0 || h <= 0) return 0;
  // Square cells, as many as the budget (integer square root, rounded up).
  int cell_px = 1;
  while (static_cast<long>(cell_px) * cell_px * budget < static_cast<long>(w) * h) ++cell_px;
  int n = 0;
  for (int cy = y0; cy < y0 + h && n < budget; cy += cell_px) {
    for (int cx = x0; cx < x0 + w && n < budget; cx += cell_px) {
      int best = kMinPointGradient2 - 1, best_x = -1, best_y = -1;
      for (int y = cy; y < cy + cell_px && y < y0 + h; ++y) {
        const std::uint8_t* row = image.row(y);
        const std::uint8_t* up = image.row(y - 1);
        const std::uint8_t* down = image.row(y + 1);
        for (int x = cx; x < cx + cell_px && x < x0 + w; ++x) {
          const int gx = row[x + 1] - row[x - 1];
          const int gy = down[x] - up[x];
          const int g2 = gx * gx + gy * gy;
          if (g2 > best) {
            best = g2;
            best_x = x;
            best_y = y;
          }
        }
      }
      if (best_x >= 0) out_px[static_cast<std::size_t>(n++)] = Vec2(best_x, best_y);
    }
  }
  return n;
}

}  // namespace uno
