#include "frontend/affine_patch_refiner.hpp"

#include <Eigen/Cholesky>
#include <cmath>
#include <cstdint>

namespace uno {
namespace {

using Vec7 = Eigen::Matrix<double, kAffineUnknowns, 1>;
using Mat7 = Eigen::Matrix<double, kAffineUnknowns, kAffineUnknowns>;

// Bilinear sample at a position whose 2x2 neighbourhood is inside the
// image (x, y >= 0, so truncation is the floor, without a libm call).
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

// Whether the 2x2 neighbourhood of (x, y) is inside the image.
bool inside(const ImageView& image, double x, double y) {
  return x >= 0.0 && y >= 0.0 && x < image.width - 1 && y < image.height - 1;
}

// Whether every bilinear sample of the warped patch stays inside the
// image: the patch is a parallelogram, so its four corners decide.
bool warped_patch_inside(const ImageView& image, const Eigen::Matrix2d& M, const Eigen::Vector2d& c) {
  for (const double sx : {-1.0, 1.0}) {
    for (const double sy : {-1.0, 1.0}) {
      const double x = c.x() + kAffinePatchHalf * (sx * M(0, 0) + sy * M(0, 1));
      const double y = c.y() + kAffinePatchHalf * (sx * M(1, 0) + sy * M(1, 1));
      if (!inside(image, x, y)) return false;
    }
  }
  return true;
}

// Bilinear sample of a u8 image; false when the 2x2 neighbourhood leaves it.
bool bilinear(const ImageView& image, double x, double y, double* value) {
  if (!inside(image, x, y)) return false;
  *value = bilinear_inside(image, x, y);
  return true;
}

// d residual / d (M00, M01, M10, M11, cx, cy, b) at the identity warp.
Vec7 steepest_descent(const PatchTemplate& t, int k, int x, int y) {
  const double gx = t.gx[static_cast<std::size_t>(k)];
  const double gy = t.gy[static_cast<std::size_t>(k)];
  Vec7 sd;
  sd << gx * x, gx * y, gy * x, gy * y, gx, gy, 1.0;
  return sd;
}

// One Gauss-Newton gradient, sum_x SD(x)^T r(x), over the warped patch;
// false when a sample leaves the image. The sums over each row are taken
// first and weighted by the row's y once, which halves the multiplies.
bool gradient(const ImageView& image, const PatchTemplate& t, const Eigen::Matrix2d& M, const Eigen::Vector2d& c,
              double offset, Vec7* g) {
  if (!warped_patch_inside(image, M, c)) return false;
  double s_gx_x = 0.0, s_gx_y = 0.0, s_gy_x = 0.0, s_gy_y = 0.0, s_gx = 0.0, s_gy = 0.0, s_r = 0.0;
  std::size_t k = 0;
  for (int y = -kAffinePatchHalf; y <= kAffinePatchHalf; ++y) {
    double row_gx = 0.0, row_gy = 0.0, row_gx_x = 0.0, row_gy_x = 0.0, row_r = 0.0;
    // Warped position of the row's first pixel, then one column step each.
    double px = c.x() + M(0, 0) * -kAffinePatchHalf + M(0, 1) * y;
    double py = c.y() + M(1, 0) * -kAffinePatchHalf + M(1, 1) * y;
    for (int x = -kAffinePatchHalf; x <= kAffinePatchHalf; ++x, ++k) {
      const double r = bilinear_inside(image, px, py) - t.value[k] - offset;
      const double gx_r = t.gx[k] * r;
      const double gy_r = t.gy[k] * r;
      row_gx += gx_r;
      row_gy += gy_r;
      row_gx_x += gx_r * x;
      row_gy_x += gy_r * x;
      row_r += r;
      px += M(0, 0);
      py += M(1, 0);
    }
    s_gx_x += row_gx_x;
    s_gy_x += row_gy_x;
    s_gx_y += row_gx * y;
    s_gy_y += row_gy * y;
    s_gx += row_gx;
    s_gy += row_gy;
    s_r += row_r;
  }
  *g << s_gx_x, s_gx_y, s_gy_x, s_gy_y, s_gx, s_gy, s_r;
  return true;
}

}  // namespace

void AffinePatchRefiner::make_template(const ImageView& image, const Vec2f& uv_px, PatchTemplate* t) const {
  t->valid = false;
  t->M = Eigen::Matrix2d::Identity();
  t->offset = 0.0;
  const double cx = uv_px.x();
  const double cy = uv_px.y();
  Mat7 H = Mat7::Zero();
  int k = 0;
  for (int y = -kAffinePatchHalf; y <= kAffinePatchHalf; ++y) {
    for (int x = -kAffinePatchHalf; x <= kAffinePatchHalf; ++x, ++k) {
      double c, left, right, up, down;
      if (!bilinear(image, cx + x, cy + y, &c) || !bilinear(image, cx + x - 1, cy + y, &left) ||
          !bilinear(image, cx + x + 1, cy + y, &right) || !bilinear(image, cx + x, cy + y - 1, &up) ||
          !bilinear(image, cx + x, cy + y + 1, &down)) {
        return;
      }
      const std::size_t i = static_cast<std::size_t>(k);
      t->value[i] = static_cast<float>(c);
      t->gx[i] = static_cast<float>(0.5 * (right - left));
      t->gy[i] = static_cast<float>(0.5 * (down - up));
      const Vec7 sd = steepest_descent(*t, k, x, y);
      H += sd * sd.transpose();
    }
  }
  // The affine part's columns scale with x, y (up to 7 px): compare the
  // smallest eigenvalue per pixel with the translation's own scale. It
  // exceeds the bound exactly when H less the bound is positive definite,
  // which a Cholesky factorisation tells for a fraction of an eigensolver's
  // cost.
  const double min_eigen = params_.min_eigen_grey2 * kAffinePatchPixels;
  if (Eigen::LLT<Mat7>(H - min_eigen * Mat7::Identity()).info() != Eigen::Success) return;
  const Eigen::LLT<Mat7> llt(H);
  if (llt.info() != Eigen::Success) return;
  t->H_inv = llt.solve(Mat7::Identity());
  t->valid = true;
}

bool AffinePatchRefiner::refine(const ImageView& image, PatchTemplate* t, Vec2f* uv_px) const {
  if (!t->valid) return false;
  Eigen::Matrix2d M = t->M;
  Eigen::Vector2d c(uv_px->x(), uv_px->y());
  const Eigen::Vector2d c_klt = c;
  double offset = t->offset;
  bool converged = false;
  for (int iteration = 0; iteration < params_.max_iterations && !converged; ++iteration) {
    Vec7 g;
    if (!gradient(image, *t, M, c, offset, &g)) return false;
    const Vec7 d = t->H_inv * g;
    // W <- W o W(d)^-1, with W(d) = [I + dM, dc; 0, 1].
    Eigen::Matrix2d dM;
    dM << 1.0 + d(0), d(1), d(2), 1.0 + d(3);
    const double det = dM(0, 0) * dM(1, 1) - dM(0, 1) * dM(1, 0);
    if (!(std::abs(det) > 0.0)) return false;
    Eigen::Matrix2d dM_inv;
    dM_inv << dM(1, 1) / det, -dM(0, 1) / det, -dM(1, 0) / det, dM(0, 0) / det;
    const Eigen::Vector2d dc(d(4), d(5));
    c = c - M * (dM_inv * dc);
    M = M * dM_inv;
    offset += d(6);
    converged = dc.norm() < params_.epsilon_px;
    // Wandering off: it would be rejected at the end anyway.
    if (!((c - c_klt).norm() <= 2.0 * params_.max_shift_px)) return false;
  }
  const double area = M(0, 0) * M(1, 1) - M(0, 1) * M(1, 0);
  if (!converged || !((c - c_klt).norm() <= params_.max_shift_px) ||
      !(area >= 1.0 / params_.max_area_ratio && area <= params_.max_area_ratio)) {
    return false;
  }
  t->M = M;
  t->offset = offset;
  *uv_px = Vec2f(static_cast<float>(c.x()), static_cast<float>(c.y()));
  return true;
}

}  // namespace uno
