// The per-pixel terms of the affine refiner's template Hessian, shared by
// every kernel set's affine_hessian. Included inside each user's unnamed
// namespace (internal linkage: see bilinear_inside.inc); includes nothing.

// SD, d residual / d (M00, M01, M10, M11, cx, cy, b) at the identity warp,
// of template pixel k at patch-centred (x, y).
void steepest_descent(const AffineTemplateView& t, int k, int x, int y, double* sd) {
  const double gx = t.gx[k];
  const double gy = t.gy[k];
  sd[0] = gx * x;
  sd[1] = gx * y;
  sd[2] = gy * x;
  sd[3] = gy * y;
  sd[4] = gx;
  sd[5] = gy;
  sd[6] = 1.0;
}

// Calls visit(sd) for every template pixel, in pixel order.
template <typename Visit>
void for_each_steepest_descent(const AffineTemplateView& t, Visit&& visit) {
  int k = 0;
  for (int y = -t.half; y <= t.half; ++y) {
    for (int x = -t.half; x <= t.half; ++x, ++k) {
      double sd[kAffineHessianSide];
      steepest_descent(t, k, x, y, sd);
      visit(sd);
    }
  }
}

// h (row-major kAffineHessianSide^2): the lower triangle from the upper.
void mirror_upper_triangle(double* h) {
  constexpr int n = kAffineHessianSide;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) h[i * n + j] = h[j * n + i];
  }
}
